// Replaces the text between <!-- NAME:start --> and <!-- NAME:end --> in a
// Markdown file, so each benchmark keeps its own section of BENCHMARKS.md current.
import { mkdirSync, readFileSync, writeFileSync } from 'node:fs';

export function writeSection(file, name, body) {
  const text = readFileSync(file, 'utf8');
  const start = `<!-- ${name}:start -->`, end = `<!-- ${name}:end -->`;
  const a = text.indexOf(start), b = text.indexOf(end);
  if (a < 0 || b < a) throw new Error(`${file} has no section ${start} … ${end}`);
  const date = new Date().toISOString().slice(0, 10);
  writeFileSync(file, `${text.slice(0, a + start.length)}\n_Run on ${date}._\n\n${body}\n${text.slice(b)}`);
}

/** Keeps a benchmark's raw results beside the report, for the plots. */
export function writeResults(name, data) {
  mkdirSync('bench/results', { recursive: true });
  writeFileSync(`bench/results/${name}.json`, `${JSON.stringify(data, null, 1)}\n`);
}
