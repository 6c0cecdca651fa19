#!/usr/bin/env node
// Entry point of the x3d-svg command; the code lives in the built dist/.
// A batch (-d) finishes later than main returns: its exit code is awaited.
import { main } from '../dist/cli/main.js';

process.exitCode = await main(process.argv.slice(2));
