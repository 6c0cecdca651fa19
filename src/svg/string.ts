/**
 * A frame as a standalone SVG document: the painter's order becomes
 * document order, one <polygon> per visible polygon.
 */

import type { Frame } from '../pipeline/frame.js';
import { escapeXml, formatNumber, hexColor, opacityText, pointsText } from './format.js';

export interface SvgTextOptions {
  /** Decimals in coordinates. */
  precision: number;
  /** Fill behind the scene, or null for none (transparent). */
  background: string | null;
  title: string;
}

export function frameToSvg(frame: Frame, o: SvgTextOptions): string {
  const w = formatNumber(frame.width, 3), h = formatNumber(frame.height, 3);
  const parts: string[] = [
    `<svg xmlns="http://www.w3.org/2000/svg" width="${w}" height="${h}" viewBox="0 0 ${w} ${h}">`,
  ];
  if (o.title) parts.push(`<title>${escapeXml(o.title)}</title>`);
  if (o.background !== null) parts.push(`<rect width="${w}" height="${h}" fill="${escapeXml(o.background)}"/>`);
  parts.push('<g>');
  const order = frame.order;
  for (let i = 0; i < frame.count; i++) {
    const p = order[i]!;
    const op = opacityText(frame.alpha[p]!);
    parts.push(`<polygon points="${pointsText(frame, p, o.precision)}" fill="${hexColor(frame.color[p]!)}"${
      op ? ` fill-opacity="${op}"` : ''}/>`);
  }
  parts.push('</g>', '</svg>');
  return parts.join('\n') + '\n';
}
