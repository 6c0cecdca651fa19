// gallery.html's own script: each card keeps its <x3d-svg> in a template
// until the card comes near the window, so the page does not fetch and
// draw every scene at once. The element itself comes from the script-tag
// bundle the page loads; this only puts the markup in place.
const slots = [...document.querySelectorAll<HTMLElement>('.scene .slot')];

function show(slot: HTMLElement): void {
  const template = slot.querySelector('template');
  if (template) slot.replaceChildren(template.content.cloneNode(true));
}

if (typeof IntersectionObserver !== 'function') {
  slots.forEach(show);
} else {
  const io = new IntersectionObserver((entries) => {
    for (const e of entries) {
      if (!e.isIntersecting) continue;
      io.unobserve(e.target);
      show(e.target as HTMLElement);
    }
  }, { rootMargin: '300px 0px' });
  for (const slot of slots) io.observe(slot);
}
