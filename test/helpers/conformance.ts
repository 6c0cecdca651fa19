// Where the NIST conformance scenes are: X3D_CONFORMANCE, or the shared
// folder beside the checkout (../shared/conformance). CI always has them and
// fails without them; a checkout elsewhere skips those tests and says so.
import { existsSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

export const CONFORMANCE_DIR = process.env.X3D_CONFORMANCE
  ?? join(dirname(fileURLToPath(import.meta.url)), '../../../shared/conformance');

export const HAVE_CONFORMANCE = existsSync(CONFORMANCE_DIR);

if (!HAVE_CONFORMANCE) {
  if (process.env.CI) throw new Error(`the NIST conformance scenes are missing at ${CONFORMANCE_DIR}`);
  console.warn(`conformance scenes not found at ${CONFORMANCE_DIR} (set X3D_CONFORMANCE): those tests are skipped`);
}
