// Writers of an element tree (the encoding-neutral tree the front ends give,
// x3d/xml.ts XmlElement) in each of X3D's text encodings, for tests that
// write one scene three ways and read it back: XML, ClassicVRML, JSON.
// Attribute values are in the XML encoding's text; each writer turns them
// into its own syntax by the field's type (the node table).
import { parseField, quoteString } from '../../src/x3d/fields.js';
import { fieldSpec } from '../../src/x3d/nodes.js';
import type { XmlElement } from '../../src/x3d/xml.js';

const attr = (el: XmlElement, name: string): string | undefined => el.attributes.find(([k]) => k === name)?.[1];
const fields = (el: XmlElement): [string, string][] =>
  el.attributes.filter(([k]) => k !== 'DEF' && k !== 'USE' && k !== 'containerField').map(([k, v]) => [k, v]);

/** Child elements grouped by the field they fill, in order of first appearance. */
function byContainer(el: XmlElement): Map<string, XmlElement[]> {
  const out = new Map<string, XmlElement[]>();
  for (const c of el.children) {
    const k = attr(c, 'containerField') ?? 'children';
    out.set(k, [...(out.get(k) ?? []), c]);
  }
  return out;
}

const xmlEscape = (s: string): string => s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/'/g, '&apos;').replace(/"/g, '&quot;');

export function toXml(scene: readonly XmlElement[]): string {
  const node = (el: XmlElement): string => {
    const attrs = el.attributes.map(([k, v]) => ` ${k}='${xmlEscape(v)}'`).join('');
    return el.children.length === 0 ? `<${el.name}${attrs}/>` : `<${el.name}${attrs}>${el.children.map(node).join('')}</${el.name}>`;
  };
  return `<X3D profile='Interchange' version='4.0'><Scene>${scene.map(node).join('')}</Scene></X3D>`;
}

/** A field's XML text as ClassicVRML writes it. */
function classicValue(node: string, field: string, text: string): string {
  const type = fieldSpec(node, field)?.type;
  if (type === 'SFString') return quoteString(text);
  if (type === 'MFString') {
    const r = parseField('MFString', text);
    return `[ ${(r.ok ? (r.value as string[]) : []).map(quoteString).join(', ')} ]`;
  }
  if (type === 'SFBool') return text.trim() === 'true' ? 'TRUE' : 'FALSE';
  if (type === 'MFBool') return `[ ${text.trim().split(/[\s,]+/).filter(Boolean).map((b) => (b === 'true' ? 'TRUE' : 'FALSE')).join(' ')} ]`;
  if (type?.startsWith('MF')) return `[ ${text} ]`;
  return text;
}

export function toClassic(scene: readonly XmlElement[]): string {
  const node = (el: XmlElement, indent: string): string => {
    const use = attr(el, 'USE');
    if (use !== undefined) return `USE ${use}`;
    const def = attr(el, 'DEF');
    const parts = fields(el).map(([k, v]) => `${indent}  ${k} ${classicValue(el.name, k, v)}`);
    for (const [k, list] of byContainer(el)) {
      const many = fieldSpec(el.name, k)?.type !== 'SFNode';
      parts.push(`${indent}  ${k} ${many ? `[\n${list.map((c) => `${indent}    ${node(c, `${indent}    `)}`).join('\n')}\n${indent}  ]` : node(list[0]!, `${indent}  `)}`);
    }
    return `${def !== undefined ? `DEF ${def} ` : ''}${el.name} {${parts.length ? `\n${parts.join('\n')}\n${indent}` : ' '}}`;
  };
  return `#X3D V4.0 utf8\nPROFILE Interchange\n${scene.map((n) => node(n, '')).join('\n')}\n`;
}

/** A field's XML text as X3D JSON writes it (numbers as their own text). */
function jsonValue(node: string, field: string, text: string): string {
  const type = fieldSpec(node, field)?.type;
  if (type === 'SFString') return JSON.stringify(text);
  if (type === 'MFString') {
    const r = parseField('MFString', text);
    return JSON.stringify(r.ok ? r.value : []);
  }
  const tokens = text.trim().split(/[\s,]+/).filter(Boolean);
  // JSON numbers are decimal: an SFImage's hexadecimal pixels written as their values
  if (type === 'SFImage') return `[${tokens.map((t) => (/^0x/i.test(t) ? String(parseInt(t, 16)) : t)).join(',')}]`;
  if (type === 'SFBool') return tokens[0] === 'true' ? 'true' : 'false';
  if (type === 'SFInt32' || type === 'SFFloat' || type === 'SFDouble' || type === 'SFTime') return tokens[0] ?? '0';
  return `[${tokens.join(',')}]`;
}

export function toJson(scene: readonly XmlElement[]): string {
  const node = (el: XmlElement): string => {
    const members = el.attributes.filter(([k]) => k !== 'containerField')
      .map(([k, v]) => `"@${k}":${k === 'DEF' || k === 'USE' ? JSON.stringify(v) : jsonValue(el.name, k, v)}`);
    for (const [k, list] of byContainer(el)) {
      const many = fieldSpec(el.name, k)?.type !== 'SFNode';
      members.push(`"-${k}":${many ? `[${list.map(node).join(',')}]` : node(list[0]!)}`);
    }
    return `{"${el.name}":{${members.join(',')}}}`;
  };
  return `{"X3D":{"encoding":"UTF-8","@profile":"Interchange","@version":"4.0","Scene":{"-children":[${scene.map(node).join(',')}]}}}`;
}
