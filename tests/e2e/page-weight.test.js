// What a visitor downloads, and how soon the first result shows, on
// localhost (issue 11, "Load only what is shown"): one embedded 2D widget,
// one embedded 3D widget, and the page above the fold. The site is built
// here as dist/ is (node scripts/build-site.mjs, no flags), into a
// temporary folder, and served by scripts/serve.cjs.
//
// Bytes: every response the browser receives for the page (HTML, scripts,
// stylesheets, the .wasm), each body gzipped here (zlib's default level, as
// a static host serves them); headers are not counted. The cache is off, so
// each run is a first visit.
// First result: the moment (performance.now(), ms from the start of the
// navigation) at which the widget first shows a number the core computed:
// for vectors, the dot product a · b in its first output; for the gimbal,
// its status line with the three ring angles (written in the same task that
// renders its 3D scene); for the page, the converter's quaternion w field.
// A MutationObserver installed before any script of the page, and every
// animation frame, look for it. The time is the best of RUNS loads: the
// machine is shared and only slower runs are noise.
const fs = require('fs');
const os = require('os');
const path = require('path');
const zlib = require('zlib');
const { execFileSync } = require('child_process');
const { serve } = require('../../scripts/serve.cjs');
const { launch } = require('./browser.cjs');

const ROOT = path.join(__dirname, '..', '..');
const RUNS = 5;
const KB = 1024;

// The targets of issue 11 (bytes gzipped, ms to the first result), printed
// by each run, and `ceiling`: what may not be exceeded today. The targets
// are not met yet (the wasm alone is 120 KB gzipped; the page's top holds two
// 3D widgets, so three.js is above its fold): the ceilings are today's sizes
// with a few KB to spare, and times with room for a loaded 2-core machine,
// so that nothing grows while issue 11 brings them down to the targets.
const TARGETS = [
  {
    name: 'embed vectors',
    url: 'embed.html#widget=vectors',
    bytes: 120 * KB,
    ms: 300,
    ceiling: { bytes: 185 * KB, ms: 900 },
    probe: { selector: '#app .widget code', property: 'textContent', pattern: '\\d' },
  },
  {
    name: 'embed gimbal (3D)',
    url: 'embed.html#widget=gimbal',
    bytes: 250 * KB,
    ms: 600,
    ceiling: { bytes: 330 * KB, ms: 1500 },
    probe: { selector: '#app .widget.gimbal', property: 'textContent', pattern: 'θ1 = -?\\d' },
  },
  {
    name: 'index.html above the fold',
    url: 'index.html',
    bytes: 200 * KB,
    ms: 400,
    ceiling: { bytes: 345 * KB, ms: 1200 },
    probe: { selector: '#converter input[aria-label="Quaternion w"]', property: 'value', pattern: '\\d' },
  },
];
// The widgets that draw 3D, the only ones whose modules may bring three.js.
const DRAWS_3D = ['view3d', 'gimbal', 'interpolation'];

const env = {};

beforeAll(async () => {
  env.dir = fs.mkdtempSync(path.join(os.tmpdir(), 'rotlab-weight-'));
  env.meta = path.join(env.dir, 'meta.json');
  env.site = path.join(env.dir, 'site');
  execFileSync(process.execPath, [path.join(ROOT, 'scripts', 'build-site.mjs'), env.site], { cwd: ROOT, stdio: 'pipe' });
  // The same build again with its metafile, outside the served folder.
  execFileSync(process.execPath, [path.join(ROOT, 'scripts', 'build-site.mjs'), path.join(env.dir, 'with-meta'), '--metafile', env.meta], {
    cwd: ROOT,
    stdio: 'pipe',
  });
  env.server = await serve(env.site, 0);
  env.url = `http://127.0.0.1:${env.server.address().port}/`;
  env.browser = await launch();
}, 180000);
afterAll(async () => {
  if (env.browser) await env.browser.close();
  if (env.server) env.server.close();
  if (env.dir) fs.rmSync(env.dir, { recursive: true, force: true });
});

// Records the first moment the probe's element shows what it looks for.
function watchFirstResult({ selector, property, pattern }) {
  const re = new RegExp(pattern);
  const check = () => {
    if (window.__firstResult !== undefined) return;
    const el = document.querySelector(selector);
    if (el && re.test(el[property] || '')) window.__firstResult = performance.now();
  };
  new MutationObserver(check).observe(document, { subtree: true, childList: true, characterData: true, attributes: true });
  const frame = () => {
    check();
    if (window.__firstResult === undefined) requestAnimationFrame(frame);
  };
  requestAnimationFrame(frame);
}

// One first visit: {ms, bytes, files: [[url, gzipped bytes]], errors}.
async function visit(target) {
  const page = await env.browser.context.newPage();
  const cdp = await page.context().newCDPSession(page);
  await cdp.send('Network.enable');
  await cdp.send('Network.setCacheDisabled', { cacheDisabled: true });
  const errors = [];
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('console', (m) => m.type() === 'error' && errors.push(m.text()));
  const responses = [];
  page.on('response', (r) => r.url().startsWith('http') && responses.push(r));
  await page.addInitScript(watchFirstResult, target.probe);
  await page.goto(env.url + target.url);
  await page.waitForFunction(() => window.__firstResult !== undefined, null, { timeout: 30000 });
  await page.waitForLoadState('networkidle');
  const ms = await page.evaluate(() => window.__firstResult);
  const files = [];
  for (const r of responses) files.push([r.url().slice(env.url.length), zlib.gzipSync(await r.body()).length]);
  await page.close();
  return { ms, bytes: files.reduce((s, [, n]) => s + n, 0), files, errors };
}

describe.each(TARGETS)('$name', (target) => {
  test(`transfers at most ${target.ceiling.bytes / KB} KB gzipped (target ${target.bytes / KB} KB) and shows its first result within ${target.ceiling.ms} ms (target ${target.ms} ms)`, async () => {
    const runs = [];
    for (let i = 0; i < RUNS; i++) runs.push(await visit(target));
    for (const r of runs) expect(r.errors).toEqual([]);
    const best = Math.min(...runs.map((r) => r.ms));
    const { bytes, files } = runs[0];
    const table = files.map(([f, n]) => `  ${(n / KB).toFixed(1).padStart(6)} KB  ${f}`).join('\n');
    console.log(
      `${target.name}: ${(bytes / KB).toFixed(1)} KB gzipped, first result ${best.toFixed(0)} ms (runs: ${runs.map((r) => r.ms.toFixed(0)).join(', ')})\n${table}`,
    );
    // Every run downloads the same files.
    for (const r of runs) expect(r.files.map(([f]) => f).sort()).toEqual(files.map(([f]) => f).sort());
    expect(bytes).toBeLessThanOrEqual(target.ceiling.bytes);
    expect(best).toBeLessThanOrEqual(target.ceiling.ms);
  }, 120000);
});

test('dist ships no source maps unless asked (--sourcemap)', () => {
  expect(fs.readdirSync(env.site).filter((f) => f.endsWith('.map'))).toEqual([]);
});

// esbuild's metafile: which modules went into which file, and which file
// imports which. A widget's module is the chunk of its dynamic import
// (lib/widgets.js load()); what it brings is that chunk and every chunk
// it imports statically.
describe('what each file brings', () => {
  const registry = fs.readFileSync(path.join(ROOT, 'web', 'lib', 'widgets.js'), 'utf8');
  const modules = [...registry.matchAll(/name: '(\w+)',\s*load: \(\) => import\('\.\.\/([^']+)'\)/g)].map(([, name, file]) => [
    name,
    `web/${file}`,
  ]);
  const outputs = () => JSON.parse(fs.readFileSync(env.meta, 'utf8')).outputs;
  const chunkOf = (o, module) => Object.keys(o).find((f) => o[f].entryPoint === module);
  function brought(o, file, seen = new Set()) {
    if (seen.has(file)) return seen;
    seen.add(file);
    for (const i of o[file].imports) if (i.kind === 'import-statement') brought(o, i.path, seen);
    return seen;
  }
  const hasThree = (o, files) => [...files].some((f) => Object.keys(o[f].inputs).some((i) => /(^|\/)node_modules\/three\//.test(i)));

  test('the registry names a module for every widget, and the build with the metafile is the one served', () => {
    expect(modules.length).toBe(16);
    expect(fs.readdirSync(path.join(env.dir, 'with-meta'))).toEqual(fs.readdirSync(env.site));
  });

  test('three.js comes only with the widgets that draw 3D, and not with the pages or rotlab.js', () => {
    const o = outputs();
    const with3d = modules.filter(([, module]) => hasThree(o, brought(o, chunkOf(o, module)))).map(([name]) => name);
    expect(with3d.sort()).toEqual([...DRAWS_3D].sort());
    for (const entry of ['web/main.js', 'web/embed.js', 'web/rotlab.js', 'web/component.js'])
      expect([entry, hasThree(o, brought(o, chunkOf(o, entry)))]).toEqual([entry, false]);
  });

  test('an embedded widget downloads the page, the core and its own module, nothing else', async () => {
    const o = outputs();
    const files = new Set(['embed.html', 'style.css', 'rotlab_core.wasm']);
    for (const module of ['web/embed.js', new Map(modules).get('vectors')])
      for (const f of brought(o, chunkOf(o, module))) files.add(path.basename(f));
    const { files: got } = await visit(TARGETS[0]);
    expect(got.map(([f]) => f.replace(/#.*/, '')).sort()).toEqual([...files].sort());
  });
});
