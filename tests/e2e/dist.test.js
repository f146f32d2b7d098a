// The static build (npm run build → dist/): built here into a temporary
// folder and served under a sub-path, /course/rotlab/, with the site's CSP,
// as a course server would. Every page works, every request stays under the
// prefix, and no file names an absolute URL.
const fs = require('fs');
const os = require('os');
const path = require('path');
const { execFileSync } = require('child_process');
const { serve } = require('../../scripts/serve.cjs');
const { launch, openPage } = require('./browser.cjs');
const { installTrap, openHtml, coursePage, widgetsSettled } = require('./hosts.cjs');
const { screenshot } = require('./site.cjs');

const ROOT = path.join(__dirname, '..', '..');
const PREFIX = '/course/rotlab/';
const env = {};

beforeAll(async () => {
  env.dir = fs.mkdtempSync(path.join(os.tmpdir(), 'rotlab-dist-'));
  execFileSync(process.execPath, [path.join(ROOT, 'scripts', 'build-site.mjs'), env.dir], { cwd: ROOT, stdio: 'pipe' });
  env.server = await serve(env.dir, 0, '127.0.0.1', { prefix: PREFIX });
  env.origin = `http://127.0.0.1:${env.server.address().port}`;
  env.url = env.origin + PREFIX;
  env.browser = await launch();
  await installTrap(env.browser.context);
  env.requests = [];
  env.browser.context.on('request', (r) => env.requests.push(r.url()));
}, 180000);
afterAll(async () => {
  if (env.browser) await env.browser.close();
  if (env.server) env.server.close();
  if (env.dir) fs.rmSync(env.dir, { recursive: true, force: true });
});

const open = async (rel) => {
  const { page, errors } = await openPage(env.browser.context, env.url + rel);
  return { page, errors };
};

test('dist holds the pages, the module, its chunks, the stylesheets and the .wasm, with relative URLs only', () => {
  const files = fs.readdirSync(env.dir);
  for (const f of [
    'index.html',
    'embed.html',
    'embedding.html',
    'rotlab.js',
    'component.js',
    'main.js',
    'embed.js',
    'embedding.js',
    'style.css',
    'rotlab-widget.css',
    'embed-resize.js',
    'rotlab_core.wasm',
  ])
    expect(files).toContain(f);
  expect(files.some((f) => /^chunk-.*\.js$/.test(f))).toBe(true);
  for (const f of files.filter((x) => /\.(html|css|js)$/.test(x))) {
    const text = fs.readFileSync(path.join(env.dir, f), 'utf8');
    expect([f, text.match(/\b(?:src|href)=["']?\/[^/]/)]).toEqual([f, null]);
    expect([f, text.match(/url\(\s*['"]?\//)]).toEqual([f, null]);
    expect([f, text.match(/\b(?:from|import)\s*\(?\s*["'](?:\/|https?:)/)]).toEqual([f, null]);
  }
});

test('the server maps only the prefix', async () => {
  const res = await fetch(`${env.origin}/index.html`);
  expect(res.status).toBe(404);
  const redirect = await fetch(env.origin + PREFIX.slice(0, -1), { redirect: 'manual' });
  expect(redirect.status).toBe(301);
  expect((await fetch(env.url)).headers.get('content-security-policy')).toMatch(/script-src 'self' 'wasm-unsafe-eval'/);
});

test('index.html under the sub-path: the page, its link and a switch of language', async () => {
  const { page, errors } = await open('#euler=ZYX:72,45,30&deg');
  expect(Number(await page.getByLabel('Angle', { exact: true }).inputValue())).toBeCloseTo(77.4452, 3);
  await page.getByLabel('Page language', { exact: true }).selectOption('zh');
  expect(await page.evaluate(() => location.pathname + location.hash)).toMatch(/^\/course\/rotlab\/#euler=ZYX:72,45,30.*&lang=zh$/);
  await page.locator('#between .embed-toggle').click();
  expect(await page.textContent('#between .embed-panel')).toContain(`${env.url}embed.html#widget=between`);
  expect(errors).toEqual([]);
  await page.close();
});

test('embed.html#widget=… under the sub-path', async () => {
  const { page, errors } = await open('embed.html#widget=gimbal&euler=XYZ:0,90,0&lang=zh');
  expect(await page.getAttribute('.widget.gimbal', 'data-lock')).toBe('locked');
  expect(await page.evaluate(() => document.documentElement.lang)).toBe('zh-CN');
  expect(errors).toEqual([]);
  await page.close();
});

test('embedding.html shows every widget live with its two snippets', async () => {
  const { page, errors } = await open('embedding.html');
  const names = await page.evaluate(() => window.rotlabWidgetList.map((w) => w.name));
  await widgetsSettled(page, names.length);
  const shown = await page.$$eval('rotlab-widget', (els) =>
    els.map((e) => [e.getAttribute('name'), e.dataset.state, !!e.shadowRoot.querySelector('.widget')]),
  );
  expect(shown).toEqual(names.map((n) => [n, 'ready', true]));
  for (const n of names) {
    const [iframe, component] = await page.$$eval(`#${n} pre code`, (els) => els.map((e) => e.textContent));
    expect(iframe).toContain(`<iframe src="${env.url}embed.html#widget=${n}"`);
    expect(component).toContain(`<rotlab-widget name="${n}"></rotlab-widget>`);
  }
  // The code follows the live widget.
  await page.locator('#between rotlab-widget input[type="text"]').first().fill('0.5');
  await page.waitForFunction(() => /between.*a=0\.5/.test(document.querySelector('#between pre code').textContent));
  // The iframe demo, sized by embed-resize.js.
  await page
    .getByRole('button', { name: /in an iframe/ })
    .first()
    .click();
  await page.waitForFunction(() => {
    const f = document.querySelector('#converter iframe');
    // contentDocument.body is null while the iframe is still loading.
    const body = f && f.contentDocument && f.contentDocument.body;
    return body && Number(f.height) > 300 && body.dataset.ready === 'true';
  });
  await page.getByLabel('Page language', { exact: true }).selectOption('zh');
  await widgetsSettled(page, names.length);
  expect(await page.$eval('#between pre code', (e) => e.textContent)).toMatch(/a=0\.5/);
  expect(await page.textContent('h1')).toBe('嵌入 RotLab');
  expect(await page.evaluate(() => [...window.rotlabMissing])).toEqual([]);
  await screenshot(page, 'dist-embedding', { fullPage: true });
  await screenshot(page, 'dist-embedding-top', { clip: { x: 0, y: 0, width: 1280, height: 1400 }, fullPage: true });
  expect(errors).toEqual([]);
  await page.close();
});

test('a course page under the sub-path with two <rotlab-widget>s of different state and language', async () => {
  const { page, errors } = await openHtml(
    env.browser.context,
    `${env.url}lecture.html`,
    coursePage(
      '<h2>Interpolation</h2><rotlab-widget id="i" name="slerp" lang="zh"></rotlab-widget>' +
        '<h2>Two vectors</h2><rotlab-widget id="b" name="between" a="0,0,1" b="0,0,-1" order="xyzw"></rotlab-widget>',
    ),
  );
  await widgetsSettled(page, 2);
  expect(await page.$eval('#i', (e) => [e.dataset.state, !!e.shadowRoot.querySelector('.widget.interpolation')])).toEqual(['ready', true]);
  expect(await page.$eval('#i', (e) => e.shadowRoot.textContent)).toMatch(/插值/);
  expect(await page.$eval('#b', (e) => e.getState())).toEqual(
    expect.arrayContaining([
      ['a', '0,0,1'],
      ['b', '0,0,-1'],
    ]),
  );
  expect(await page.$eval('#b', (e) => e.shadowRoot.textContent)).toMatch(/opposite/);
  await screenshot(page, 'dist-component-page', { fullPage: true });
  expect(errors).toEqual([]);
  await page.close();
});

test('every request stayed under the prefix', () => {
  const outside = env.requests.filter((u) => !u.startsWith('data:') && !u.startsWith(env.url));
  expect(outside).toEqual([]);
  expect(env.requests.length).toBeGreaterThan(10);
});
