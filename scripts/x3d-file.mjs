// The frame of an X3D file as the scene scripts write it: XML declaration,
// DOCTYPE, <head> metas, and a Scene opening with WorldInfo and a Viewpoint.
export function x3dFile({ meta, title, viewpoint, body }) {
  const metas = Object.entries(meta).map(([name, content]) => `    <meta name="${name}" content="${content}"/>\n`).join('');
  return `<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE X3D PUBLIC "ISO//Web3D//DTD X3D 3.3//EN" "http://www.web3d.org/specifications/x3d-3.3.dtd">
<X3D profile="Interchange" version="3.3">
  <head>
${metas}  </head>
  <Scene>
    <WorldInfo title="${title}"/>
    <Viewpoint ${viewpoint}/>
${body}  </Scene>
</X3D>
`;
}
