/**
 * The element's shadow style: the frame (toolbar above, picture below), the
 * status line, the keys panel; light and dark chrome; bigger targets for
 * touch; and print, where only the picture shows.
 */
export const STYLE = `
:host { display: inline-block; position: relative; box-sizing: border-box; overflow: hidden; vertical-align: top;
  width: var(--x3d-svg-width, 400px); height: var(--x3d-svg-height, 300px); contain: content; font: 13px/1.4 system-ui, sans-serif;
  color-scheme: light dark;
  --_fg: #1d1d1f; --_muted: #555; --_bar: #f2f2f2; --_line: #c4c4c4; --_button: #fff; --_hover: #e3ecfb; --_focus: #1a73e8;
  --_place: #f4f4f4; --_error-fg: #7a1010; --_error-bg: #fdecec; --_error-line: #c62828; --_panel: #fff; }
@media (prefers-color-scheme: dark) {
  :host { --_fg: #e8eaed; --_muted: #bdc1c6; --_bar: #202124; --_line: #5f6368; --_button: #303134; --_hover: #3c4a5e; --_focus: #8ab4f8;
    --_place: #292a2d; --_error-fg: #ffb4ab; --_error-bg: #3c1212; --_error-line: #f28b82; --_panel: #292a2d; }
}
:host([hidden]) { display: none; }
.frame { display: flex; flex-direction: column; width: 100%; height: 100%; }
.view { flex: 1 1 auto; min-height: 0; position: relative; }
.stage { position: absolute; inset: 0; }
svg { display: block; width: 100%; height: 100%; }
svg:focus { outline: none; }
svg:focus-visible { outline: 3px solid var(--_focus); outline-offset: -3px; }
.status { position: absolute; inset: 0; display: flex; align-items: center; justify-content: center; padding: 1em;
  box-sizing: border-box; text-align: center; color: var(--_muted); background: var(--_place); }
.status[hidden] { display: none; }
.status.error { inset: auto 0 0 0; display: block; text-align: left; color: var(--_error-fg); background: var(--_error-bg);
  border-top: 2px solid var(--_error-line); white-space: pre-wrap; overflow-wrap: anywhere; max-height: 100%; overflow: auto; }
.status.error.alone { inset: 0; border: 2px solid var(--_error-line); }
.status.error strong { display: block; }
.toolbar { flex: none; display: flex; flex-wrap: wrap; align-items: center; gap: 2px; padding: 2px; color: var(--_fg);
  background: var(--_bar); border-bottom: 1px solid var(--_line); }
.toolbar[hidden] { display: none; }
.toolbar button, .toolbar select, .keys button { box-sizing: border-box; font: inherit; font-size: 12px; line-height: 1.3; padding: 1px 5px; margin: 0;
  color: var(--_fg); background: var(--_button); border: 1px solid var(--_line); border-radius: 3px; }
.toolbar button, .keys button { flex: none; white-space: nowrap; cursor: pointer; }
.toolbar select { flex: 0 1 auto; min-width: 0; max-width: 100%; text-overflow: ellipsis; }
.toolbar .end { margin-right: 6px; }
.toolbar button:hover, .toolbar select:hover, .keys button:hover { background: var(--_hover); }
.toolbar button:focus-visible, .toolbar select:focus-visible, .keys button:focus-visible { outline: 2px solid var(--_focus); outline-offset: 1px; }
.toolbar .help { margin-left: auto; min-width: 2em; font-weight: 600; }
.toolbar .help[aria-expanded=true] { background: var(--_hover); border-color: var(--_focus); }
.keys { position: absolute; top: 4px; right: 4px; z-index: 1; box-sizing: border-box; max-width: calc(100% - 8px); max-height: calc(100% - 8px);
  overflow: auto; padding: 4px 8px 6px; font-size: 12px; color: var(--_fg); background: var(--_panel); border: 1px solid var(--_line);
  border-radius: 6px; box-shadow: 0 2px 10px rgba(0, 0, 0, 0.3); }
.keys[hidden] { display: none; }
.keys:focus { outline: none; }
.keys:focus-visible { outline: 2px solid var(--_focus); }
.keys-head { display: flex; align-items: center; justify-content: space-between; gap: 12px; margin-bottom: 4px; font-weight: 600; }
.keys dl { display: grid; grid-template-columns: fit-content(45%) auto; gap: 2px 12px; margin: 0; }
.keys dt { font-weight: 600; }
.keys dd { margin: 0; }
@media (pointer: coarse) {
  .toolbar { gap: 4px; padding: 4px; }
  .toolbar button, .toolbar select, .keys button { min-height: 32px; min-width: 32px; font-size: 13px; padding: 2px 6px; }
}
.sr { position: absolute; width: 1px; height: 1px; overflow: hidden; clip-path: inset(50%); white-space: nowrap; }
@media print {
  :host { break-inside: avoid; }
  .toolbar, .keys, .status:not(.alone), iframe { display: none !important; }
  svg { print-color-adjust: exact; -webkit-print-color-adjust: exact; }
  svg:focus-visible { outline: none; }
}
`;
