// Build the studio's front end.
//
//   node scripts/build.mjs             the shipped bundle (src/main.js) into src/rigkit/web/static/,
//                                      served by `rigkit serve`
//   node scripts/build.mjs --test DIR  the browser tests' bundle (src/testing.js: main.js plus the
//                                      window.rigkit hooks) into DIR, served by the tests' own server
//
// The test hooks are only reachable from src/testing.js, so the shipped bundle has none of them.
import { build } from 'esbuild';
import fs from 'node:fs';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const src = path.resolve(here, '..', 'src');
const testAt = process.argv.indexOf('--test');
const test = testAt >= 0;
if (test && !process.argv[testAt + 1]) throw new Error('--test needs an output folder');
const out = test ? path.resolve(process.argv[testAt + 1]) : path.resolve(here, '..', '..', 'src', 'rigkit', 'web', 'static');

fs.rmSync(out, { recursive: true, force: true });
fs.mkdirSync(out, { recursive: true });
await build({
  entryPoints: [path.join(src, test ? 'testing.js' : 'main.js')],
  bundle: true,
  format: 'esm',
  target: 'es2020',
  minify: true,
  sourcemap: false,
  legalComments: 'eof',
  outfile: path.join(out, 'app.js'),
  logLevel: 'warning',
});
for (const f of ['index.html', 'style.css']) fs.copyFileSync(path.join(src, f), path.join(out, f));
console.log(`built ${test ? out : path.relative(process.cwd(), out)}${test ? ' (with the test hooks)' : ''}: ${fs.readdirSync(out).join(', ')}`);
