// Builds the viewer: bundles src/main.js with three.js (from node_modules) into one self-contained page,
// OUT/index.html (default: dist/). Nothing is fetched when the page runs. Usage: node build.mjs [OUT_DIR]
import { build } from 'esbuild';
import { mkdirSync, readFileSync, renameSync, writeFileSync } from 'node:fs';
import { join } from 'node:path';

const here = new URL('.', import.meta.url).pathname;
const out = process.argv[2] || join(here, 'dist');
const result = await build({
  entryPoints: [join(here, 'src/main.js')],
  bundle: true,
  minify: true,
  format: 'iife',
  write: false,
  legalComments: 'none',
});
const js = result.outputFiles[0].text.replace(/<\/script/g, '<\\/script');
const html = readFileSync(join(here, 'src/index.html'), 'utf8').replace('/*BUNDLE*/', () => js);
mkdirSync(out, { recursive: true });
const tmp = join(out, 'index.html.tmp');
writeFileSync(tmp, html);
renameSync(tmp, join(out, 'index.html'));
console.log(`viewer: ${join(out, 'index.html')} (${(html.length / 1024).toFixed(0)} KiB)`);
