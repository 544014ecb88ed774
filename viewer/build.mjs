// Builds the viewer page template: esbuild bundles src/main.js (our code, three.js and uPlot)
// into one minified script and one stylesheet, inlined into src/template.html. `handy view`
// replaces the template's data placeholder with a replay's data (src/io/replay.cc).
//
//   node viewer/build.mjs OUT/handy-viewer.html      (the CMake build runs this)
import * as esbuild from 'esbuild';
import { readFileSync, writeFileSync, renameSync, mkdirSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = dirname(fileURLToPath(import.meta.url));
const out = process.argv[2];
if (!out) {
  console.error('usage: node build.mjs OUT/handy-viewer.html');
  process.exit(2);
}
const DATA = '@@HANDY_REPLAY_DATA@@';  // io::kReplayDataPlaceholder

const result = await esbuild.build({
  entryPoints: [join(here, 'src/main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  target: 'es2020',
  write: false,
  outdir: 'bundle',
  legalComments: 'eof',
  logLevel: 'warning',
});
const pick = (ext) => result.outputFiles.find((f) => f.path.endsWith(ext)).text;
// Inline code must not close its own element; nothing but the data slot may hold the placeholder.
const js = pick('.js').replace(/<\/script/gi, '<\\/script');
const css = pick('.css').replace(/<\/style/gi, '<\\/style');
if (js.includes(DATA) || css.includes(DATA)) throw new Error('the bundle contains the data placeholder');

const template = readFileSync(join(here, 'src/template.html'), 'utf8');
if (template.split(DATA).length !== 2) throw new Error('src/template.html needs exactly one data placeholder');
const page = template
  .replace('/*@@HANDY_STYLE@@*/', () => css)
  .replace('/*@@HANDY_SCRIPT@@*/', () => js);
mkdirSync(dirname(out), { recursive: true });
writeFileSync(out + '.partial', page);
renameSync(out + '.partial', out);
console.log(`viewer: ${out} (${(page.length / 1024).toFixed(0)} KiB)`);
