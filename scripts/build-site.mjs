// Bundles the playground (web/) with esbuild into a static folder that works
// from any static host and any sub-path (/course/rotlab/): every URL in it is
// relative, and everything comes from the site's own origin.
//   node scripts/build-site.mjs [out-dir] [--sourcemap] [--metafile FILE]
//   (default build/site; npm run build: dist; --sourcemap: with .map files;
//   --metafile: esbuild's account of which module went into which file)
// Out: index.html (the page), embed.html (one widget for an iframe),
// embedding.html (every widget with its code), rotlab.js (loadRotLab and
// <rotlab-widget>), component.js (what the element loads when first used),
// their main.js, embed.js and embedding.js, the shared chunk-*.js (the
// core and each widget's module, loaded when a widget is shown),
// style.css (the pages), rotlab-widget.css (inside <rotlab-widget>),
// embed-resize.js (for pages with iframes), rotlab_core.wasm.
import { build } from 'esbuild';
import { copyFileSync, mkdirSync, readdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { basename, dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';

const root = join(dirname(fileURLToPath(import.meta.url)), '..');
const web = join(root, 'web');
const args = process.argv.slice(2);
const sourcemap = args.includes('--sourcemap');
const metafile = args.includes('--metafile') ? resolve(args[args.indexOf('--metafile') + 1]) : null;
const dir = args.find((a, i) => !a.startsWith('--') && args[i - 1] !== '--metafile');
const out = dir ? resolve(dir) : join(root, 'build', 'site');
mkdirSync(out, { recursive: true });
// Chunks of an earlier build have other hashes, and its maps may not be wanted.
for (const f of readdirSync(out)) if (/^chunk-.*\.js$|\.map$/.test(f)) rmSync(join(out, f));

// One build for every entry, so that each module is in one file only: the
// core (rotlab.js's loadRotLab, its glue, the message catalogue) is one
// chunk that the pages, rotlab.js and component.js share (one core per
// page, found next to the chunk by import.meta.url), and each widget is
// imported (lib/widgets.js load()) from chunks of its own, three.js only
// with the widgets that draw 3D. rotlab.js imports ./component.js when the
// first <rotlab-widget> connects.
const result = await build({
  entryPoints: Object.fromEntries(['rotlab', 'main', 'embed', 'embedding', 'component'].map((n) => [n, join(web, `${n}.js`)])),
  outdir: out,
  bundle: true,
  splitting: true,
  format: 'esm',
  target: 'es2020',
  minify: true,
  sourcemap,
  metafile: true,
  chunkNames: 'chunk-[hash]',
  // Emscripten's Node branch requires these; it never runs in a browser.
  external: ['fs', 'path', 'crypto'],
  logLevel: 'warning',
});
if (metafile) writeFileSync(metafile, JSON.stringify(result.metafile));

// Each page names, before its script, what that script imports at once (the
// chunks of its static imports) and the core's .wasm, so that the browser
// fetches them side by side instead of one after the other.
const { outputs } = result.metafile;
function staticImports(file, seen = new Set()) {
  for (const i of outputs[file].imports)
    if (i.kind === 'import-statement' && !seen.has(i.path)) {
      seen.add(i.path);
      staticImports(i.path, seen);
    }
  return seen;
}
function withPreloads(html, script) {
  const file = Object.keys(outputs).find((f) => outputs[f].entryPoint === `web/${script}`);
  const links = [...staticImports(file)].map((f) => `<link rel="modulepreload" href="${basename(f)}" />`);
  links.push('<link rel="preload" href="rotlab_core.wasm" as="fetch" type="application/wasm" crossorigin />');
  const tag = `<script type="module" src="${script}"></script>`;
  if (!html.includes(tag)) throw new Error(`build-site: no ${tag}`);
  return html.replace(tag, [...links, tag].join('\n    '));
}
for (const [page, script] of [
  ['index.html', 'main.js'],
  ['embed.html', 'embed.js'],
  ['embedding.html', 'embedding.js'],
])
  writeFileSync(join(out, page), withPreloads(readFileSync(join(web, page), 'utf8'), script));
copyFileSync(join(web, 'embed-resize.js'), join(out, 'embed-resize.js'));

// style.css: the page's stylesheet, then each widget's from web/css/.
const css = [
  join(web, 'style.css'),
  ...readdirSync(join(web, 'css'))
    .sort()
    .map((f) => join(web, 'css', f)),
]
  .map((f) => readFileSync(f, 'utf8'))
  .join('\n');
writeFileSync(join(out, 'style.css'), css);
// rotlab-widget.css, for the shadow root of <rotlab-widget>: the same rules
// with the document's :root turned into the element (:host), light unless
// theme="dark", or theme="auto" to follow the system, then its own box.
const forHost = css
  .replace(/:root:not\(\[data-theme='light'\]\)/g, ":host([theme='auto'])")
  .replace(/:root\[data-theme='(\w+)'\]/g, ":host([theme='$1'])")
  .replace(/:root/g, ':host');
writeFileSync(join(out, 'rotlab-widget.css'), `${forHost}\n${readFileSync(join(web, 'component.css'), 'utf8')}`);

copyFileSync(join(root, 'build', 'wasm', 'rotlab_core.wasm'), join(out, 'rotlab_core.wasm'));
console.log(`site: ${out}`);
