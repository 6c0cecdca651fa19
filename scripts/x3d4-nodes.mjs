// Writes src/x3d/x3d4-nodes.ts from the X3D Unified Object Model (X3DUOM),
// the machine-readable form of ISO/IEC 19775-1:2023 that the Web3D
// Consortium publishes at
// https://www.web3d.org/specifications/X3dUnifiedObjectModel-4.0.xml:
// every concrete node with its default containerField and the fields that
// hold nodes (SFNode or MFNode, initializable, metadata and IS left out).
//
//   node scripts/x3d4-nodes.mjs X3dUnifiedObjectModel-4.0.xml
import { readFileSync, writeFileSync } from 'node:fs';
import { XMLParser } from 'fast-xml-parser';

const file = process.argv[2];
if (!file) {
  console.error('usage: node scripts/x3d4-nodes.mjs X3dUnifiedObjectModel-4.0.xml');
  process.exit(2);
}
const uom = new XMLParser({ ignoreAttributes: false, attributeNamePrefix: '', isArray: (name) => name === 'ConcreteNode' || name === 'field' })
  .parse(readFileSync(file, 'utf8')).X3dUnifiedObjectModel;
const rows = [];
for (const n of uom.ConcreteNodes.ConcreteNode) {
  const fields = (n.InterfaceDefinition.field ?? [])
    .filter((f) => (f.type === 'SFNode' || f.type === 'MFNode') && (f.accessType === 'inputOutput' || f.accessType === 'initializeOnly'))
    .map((f) => f.name)
    .filter((name) => name !== 'metadata' && name !== 'IS');
  const container = n.containerField?.default ?? n.InterfaceDefinition.containerField?.default;
  if (!container) throw new Error(`${n.name} has no default containerField`);
  rows.push(`  ${n.name}: ['${container}', '${fields.join(' ')}'],`);
}
rows.sort((a, b) => a.localeCompare(b));
writeFileSync('src/x3d/x3d4-nodes.ts', `/**
 * Every concrete node of X3D 4.0 (ISO/IEC 19775-1:2023), as the X3D
 * Unified Object Model lists it: its default containerField, and the
 * fields that hold nodes (besides metadata), space-separated. Written by
 * scripts/x3d4-nodes.mjs; do not edit by hand.
 */

export const X3D4_NODES: Readonly<Record<string, readonly [containerField: string, nodeFields: string]>> = {
${rows.join('\n')}
};
`);
console.log(`${rows.length} nodes`);
