#!/usr/bin/env node
// Entry point of the x3d-svg command; the code lives in the built dist/.
import { main } from '../dist/cli.js';

process.exitCode = main(process.argv.slice(2));
