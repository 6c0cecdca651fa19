// Hostile input in a real page, in Debian's headless Chromium: the
// script-tag bundle's <x3d-svg> on files past each limit, a server that
// never stops sending, other formats and a DOCTYPE that declares an entity
// — each ends in a message naming what stopped it, the page stays
// responsive and the last good picture stays. And the XML scan held
// against Chromium's own XML parser, on random documents made to trip
// scanners up: whatever the scan lets through, Chromium reads to the same
// elements and attributes as fast-xml-parser.
import { gzipSync } from 'node:zlib';
import { createServer, type Server } from 'node:http';
import fc from 'fast-check';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Browser, Page } from 'playwright-core';
import { parseXmlWithoutDom } from '../../src/x3d/xml-fxp.js';
import { X3DParseError, blankMarkup, scanXml } from '../../src/x3d/xml.js';
import { launch, serve } from '../helpers/browser.js';
import { grid, lumpyMesh, useChain, useTree } from '../robustness/bombs.mjs';
import { plain, xmlDocument } from '../robustness/xml-arbitraries.js';

const SEED = '<X3D><Scene><Viewpoint position="0 0 6"/><Shape><Appearance><Material diffuseColor="1 0 0"/></Appearance><Box/></Shape></Scene></X3D>';
const INJECTION = `<!DOCTYPE X3D [<!-- ' --><!ENTITY t "INJECTED"><!-- ' --><!ATTLIST WorldInfo title CDATA "&t;">]>
<X3D><Scene><WorldInfo/><Shape><Box/></Shape></Scene></X3D>`;

let browser: Browser;
let page: Page;
let site: Awaited<ReturnType<typeof serve>>;
/** A server of its own for bodies that go on and on, or that claim to. */
let streams: Server;
let streamsUrl = '';
const pageErrors: string[] = [];

beforeAll(async () => {
  site = await serve('.', {
    '/hostile.html': '<!doctype html><meta charset="utf-8"><link rel="icon" href="data:,"><body><script src="dist/x3d-svg.iife.js"></script></body>',
    '/seed.x3d': SEED,
    '/grid.x3d': grid(3000, 3000),
    '/chain.x3d': useChain(600),
    '/instances.x3d': useTree(lumpyMesh(32, 32), 3, 10),
    '/classic.x3dv': '#X3D V3.3 utf8\nPROFILE Interchange\nShape { geometry Box { size 1 2 } }\n',
    '/injection.x3d': INJECTION,
  });
  streams = createServer((req, res) => {
    const headers = { 'access-control-allow-origin': '*', 'content-type': 'model/x3d+xml' };
    if (req.url === '/endless.x3d') {
      res.writeHead(200, headers);
      const chunk = Buffer.alloc(1 << 20, 0x20);
      const more = (): void => { if (!res.destroyed) res.write(chunk, () => setImmediate(more)); };
      res.write('<X3D><Scene>');
      more();
    } else if (req.url === '/declared.x3d') {
      res.writeHead(200, { ...headers, 'content-length': String(200 * 1024 * 1024) });
      res.write('<X3D>');
      // and then nothing: the declared length alone is refused
    } else if (req.url === '/gzipped.x3dz') {
      // a gzip header and nothing after it
      res.writeHead(200, headers);
      res.end(Buffer.from([0x1f, 0x8b, 8, 0, 0, 0, 0, 0, 0, 3]));
    } else if (req.url === '/bomb.x3dz') {
      // 200 MiB of spaces in about 200 KB
      res.writeHead(200, headers);
      res.end(gzipSync(Buffer.concat([Buffer.from('<X3D><Scene>'), Buffer.alloc(200 << 20, 0x20), Buffer.from('</Scene></X3D>')]), { level: 1 }));
    } else if (req.url === '/seed.x3dz') {
      res.writeHead(200, headers);
      res.end(gzipSync(Buffer.from(SEED)));
    } else {
      res.writeHead(404, headers);
      res.end();
    }
  });
  await new Promise<void>((ok) => streams.listen(0, '127.0.0.1', ok));
  streamsUrl = `http://127.0.0.1:${(streams.address() as { port: number }).port}`;
  browser = await launch();
  page = await browser.newPage();
  page.on('pageerror', (e) => pageErrors.push(String(e)));
  await page.goto(`${site.url}/hostile.html`);
}, 60_000);

afterAll(async () => {
  await browser?.close();
  await site?.close();
  streams?.closeAllConnections();
  await new Promise<void>((ok) => (streams ? streams.close(() => ok()) : ok()));
});

/** Loads `src` into one element that first showed the seed: its error, and whether the seed's picture is still there. */
async function loadOver(src: string): Promise<{ error: string | null; status: string; kept: boolean; responsive: boolean }> {
  return page.evaluate(async (url) => {
    const el = document.createElement('x3d-svg') as HTMLElement & { ready: Promise<void>; error: Error | null };
    el.setAttribute('width', '160');
    el.setAttribute('height', '120');
    el.setAttribute('src', 'seed.x3d');
    document.body.append(el);
    await el.ready;
    const before = el.shadowRoot!.querySelector('svg')!.innerHTML;
    const failed = new Promise<void>((ok) => el.addEventListener('error', () => ok(), { once: true }));
    el.setAttribute('src', url);
    await failed;
    // the page answers at once: a timer set now fires within a frame or two
    const t0 = performance.now();
    await new Promise((ok) => setTimeout(ok, 0));
    const responsive = performance.now() - t0 < 1000;
    const r = {
      error: el.error?.message ?? null,
      status: el.shadowRoot!.querySelector('.status')!.textContent ?? '',
      kept: el.shadowRoot!.querySelector('svg')!.innerHTML === before && before.includes('<'),
      responsive,
    };
    el.remove();
    return r;
  }, src);
}

describe('the element on hostile files keeps its last good picture and says what stopped it', () => {
  for (const [what, src, message] of [
    ['a 93-byte grid of nine million points', 'grid.x3d', /<ElevationGrid> declares 17,988,002 polygons .*\(maxPolygons\)/],
    ['a USE chain 600 deep', 'chain.x3d', /the scene nests deeper than 512 levels through DEF\/USE .* the limit is maxDepth/],
    ['a mesh USEd 1,111 times', 'instances.x3d', /the scene's meshes declare more than 1,000,000 polygons/],
    ['ClassicVRML that does not parse', 'classic.x3dv', /expected value 3 of 3 of field 'size' of 'Box' \(a number\), found '}'/],
    ['a DOCTYPE that declares an entity behind a quote in a comment', 'injection.x3d', /entity declarations are not supported/],
  ] as const) {
    it(what, async () => {
      const r = await loadOver(src);
      expect(r.error).toMatch(message);
      expect(r.status).toMatch(message);
      expect(r.kept).toBe(true);
      expect(r.responsive).toBe(true);
    });
  }

  it('a server that never stops sending: the body is read until maxBytes and the request given up', async () => {
    const r = await loadOver(`${streamsUrl}/endless.x3d`);
    expect(r.error).toBe('the file is more than 134,217,728 bytes long (the limit maxBytes)');
    expect(r.kept).toBe(true);
  });

  it('a Content-Length past maxBytes is refused before the body is read', async () => {
    const r = await loadOver(`${streamsUrl}/declared.x3d`);
    expect(r.error).toBe('the file is more than 134,217,728 bytes long (the limit maxBytes)');
  });

  it('a gzip file whose data is cut off is named as one', async () => {
    const r = await loadOver(`${streamsUrl}/gzipped.x3dz`);
    expect(r.error).toMatch(/gzipped\.x3dz:1:1: the file is gzip-compressed, but its data is damaged/);
    expect(r.kept).toBe(true);
  });

  it('a gzip file that inflates past maxBytes stops there', async () => {
    const r = await loadOver(`${streamsUrl}/bomb.x3dz`);
    expect(r.error).toBe('the file inflates to more than 134,217,728 bytes (the limit maxBytes)');
    expect(r.kept).toBe(true);
    expect(r.responsive).toBe(true);
  });

  it('a gzip file that is an X3D file is drawn as the file itself is', async () => {
    const drawn = await page.evaluate(async (urls) => {
      const pictures: string[] = [];
      for (const url of urls) {
        const el = document.createElement('x3d-svg') as HTMLElement & { ready: Promise<void>; error: Error | null };
        el.setAttribute('width', '160');
        el.setAttribute('height', '120');
        el.setAttribute('src', url);
        document.body.append(el);
        await el.ready;
        pictures.push(el.error ? `error: ${el.error.message}` : el.shadowRoot!.querySelector('svg')!.innerHTML);
        el.remove();
      }
      return pictures;
    }, [`${streamsUrl}/seed.x3dz`, 'seed.x3d']);
    expect(drawn[0]).not.toMatch(/^error/);
    expect(drawn[0]).toMatch(/<path /);
    // the same picture, but for the element's own id prefix
    const own = (svg: string): string => svg.replace(/x3dsvg[0-9a-z]+-\d+/g, 'id');
    expect(own(drawn[0]!)).toBe(own(drawn[1]!));
  });

  it('the injected entity never reaches the page, through the DOM front end either', async () => {
    const r = await page.evaluate((text) => {
      try {
        (window as any).X3DSVG.parseX3D(text, { parser: 'dom' });
        return 'parsed';
      } catch (e) {
        return (e as Error).message;
      }
    }, INJECTION);
    expect(r).toMatch(/^<input>:1:26: entity declarations are not supported/);
    expect(pageErrors).toEqual([]);
  });
});

describe('the scan against Chromium\'s XML parser', () => {
  it('what the scan lets through, Chromium reads to the same tree as fast-xml-parser; what Chromium refuses, the scan refuses', async () => {
    // `X3DSVG_PROPERTY_RUNS=full` checks many more
    const docs = fc.sample(xmlDocument, { seed: 20261221, numRuns: process.env['X3DSVG_PROPERTY_RUNS'] === 'full' ? 20_000 : 1500 });
    const chromium = await page.evaluate((texts) => {
      const tree = (el: Element): unknown => ({
        name: el.nodeName,
        attributes: Array.from(el.attributes, (a) => [a.name, a.value]),
        children: Array.from(el.children, tree),
      });
      return texts.map((t) => {
        const doc = new DOMParser().parseFromString(t, 'application/xml');
        return doc.getElementsByTagName('parsererror').length > 0 || !doc.documentElement ? null : tree(doc.documentElement);
      });
    }, docs);
    let passed = 0, refusedBoth = 0, refusedByScanOnly = 0;
    docs.forEach((text, i) => {
      let blanks: number[] | null = null;
      try {
        blanks = scanXml(text, { maxDepth: 512, maxElements: 1e6, maxValues: 1e6 }).blanks;
      } catch (e) {
        if (!(e instanceof X3DParseError)) throw e;
      }
      if (blanks !== null) {
        expect(chromium[i], `Chromium refused what the scan let through:\n${text}`).not.toBeNull();
        expect(plain(parseXmlWithoutDom(blankMarkup(text, blanks), 'f', 512)), text).toEqual(plain(chromium[i] as never));
        passed++;
      } else if (chromium[i] === null) {
        refusedBoth++;
      } else {
        refusedByScanOnly++;
      }
    });
    expect(passed).toBeGreaterThan(50);
    expect(refusedBoth).toBeGreaterThan(50);
    expect(refusedByScanOnly).toBeGreaterThan(10);
  });
});
