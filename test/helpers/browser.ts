// Debian's Chromium, driven by playwright-core, and a static file server on
// loopback for the pages under test. Tests that use it need `chromium`
// installed (.ci/run installs it).
import { existsSync } from 'node:fs';
import { chromium, type Browser } from 'playwright-core';

import { CHROMIUM, FLAGS } from './browser-serve.mjs';

export { CHROMIUM, FLAGS };

export function launch(): Promise<Browser> {
  if (!existsSync(CHROMIUM)) throw new Error(`Chromium not found at ${CHROMIUM}; install Debian's chromium package`);
  return chromium.launch({ executablePath: CHROMIUM, args: FLAGS });
}

export { serve } from './browser-serve.mjs';
