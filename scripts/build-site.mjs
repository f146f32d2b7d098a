// Bundles the playground (web/) with esbuild into build/site: the page, its
// stylesheet, one JavaScript bundle (three.js included) and the .wasm, all
// from the page's own origin.
import { build } from 'esbuild';
import { copyFileSync, mkdirSync, readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
// node scripts/build-site.mjs [out-dir]   (default build/site)
const out = process.argv[2] ? resolve(process.argv[2]) : join(root, 'build', 'site');
mkdirSync(out, { recursive: true });

const common = {
  bundle: true,
  format: 'esm',
  target: 'es2020',
  minify: true,
  sourcemap: true,
  // Emscripten's Node branch requires these; it never runs in a browser.
  external: ['fs', 'path', 'crypto'],
  logLevel: 'warning',
};
// rotlab.js: the browser's ES module exporting loadRotLab (contract v1), the
// core and its wasm glue inside.
await build({ ...common, entryPoints: [join(root, 'web', 'rotlab.js')], outfile: join(out, 'rotlab.js') });
// The pages import ./rotlab.js at run time rather than a copy of it.
const rotlabExternal = {
  name: 'rotlab-external',
  setup(b) {
    b.onResolve({ filter: /^\.\/rotlab\.js$/ }, () => ({ path: './rotlab.js', external: true }));
  },
};
// main.js: the page; embed.js: one widget for an iframe.
for (const page of ['main', 'embed']) {
  await build({ ...common, entryPoints: [join(root, 'web', `${page}.js`)], outfile: join(out, `${page}.js`), plugins: [rotlabExternal] });
}
for (const html of ['index.html', 'embed.html']) copyFileSync(join(root, 'web', html), join(out, html));
// One stylesheet: the page's, then each widget's from web/css/.
const css = [join(root, 'web', 'style.css'), ...readdirSync(join(root, 'web', 'css')).sort().map((f) => join(root, 'web', 'css', f))];
writeFileSync(join(out, 'style.css'), css.map((f) => readFileSync(f, 'utf8')).join('\n'));
copyFileSync(join(root, 'build', 'wasm', 'rotlab_core.wasm'), join(out, 'rotlab_core.wasm'));
console.log(`site: ${out}`);
