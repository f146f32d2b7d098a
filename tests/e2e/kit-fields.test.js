// The kit's fields (web/kit/fields.js) in Chromium: the full-precision value
// behind the rounded text a field shows, kept until the person edits that
// field; a change of unit that keeps every value; errors marked on the
// field. The module is bundled on its own into a blank page.
const path = require('path');
const { buildSync } = require('esbuild');
const { launch } = require('./browser.cjs');

const ROOT = path.join(__dirname, '..', '..');
let browser;
let page;

beforeAll(async () => {
  const { outputFiles } = buildSync({
    stdin: { contents: "export * from './web/kit/fields.js'; export { translator } from './web/lib/i18n.js';", resolveDir: ROOT },
    bundle: true,
    format: 'iife',
    globalName: 'kit',
    write: false,
    logLevel: 'error',
  });
  browser = await launch();
  page = await browser.context.newPage();
  await page.setContent('<!doctype html><meta charset="utf-8"><main id="app"></main>');
  await page.addScriptTag({ content: outputFiles[0].text });
  // Two fields: a plain number (parse: Number, throwing on what is not one)
  // and an angle shown in the unit of window.degrees, read in it too.
  await page.evaluate(() => {
    const strict = (text) => {
      const x = Number(text);
      if (text.trim() === '' || !Number.isFinite(x)) throw Object.assign(new Error(`not a number: ${text}`), { own: true });
      return x;
    };
    window.degrees = true;
    const k = 180 / Math.PI;
    window.plain = window.kit.field('plain', { parse: strict });
    window.angle = window.kit.field('angle', {
      parse: (s) => strict(s) / (window.degrees ? k : 1),
      show: (x) => String(Number((window.degrees ? x * k : x).toFixed(window.degrees ? 4 : 6))),
    });
    document.getElementById('app').append(window.plain.el, window.angle.el);
  });
});
afterAll(() => browser && browser.close());

const evaluate = (fn, arg) => page.evaluate(fn, arg);
const box = (label) => page.getByLabel(label, { exact: true });

test('a value set shows rounded and is used whole, until the person types', async () => {
  await evaluate(() => (window.plain.value = 1 / 3));
  expect(await box('plain').inputValue()).toBe('0.333333');
  expect(await evaluate(() => window.plain.value)).toBe(1 / 3);
  expect(await evaluate(() => window.plain.text)).toBe('0.333333');
  // Retyping what it shows is the person's number now.
  await box('plain').fill('0.333333');
  expect(await evaluate(() => window.plain.value)).toBe(0.333333);
  await box('plain').fill('2');
  expect(await evaluate(() => window.plain.value)).toBe(2);
});

test('setting a text drops the value behind it', async () => {
  await evaluate(() => (window.plain.value = Math.PI));
  await evaluate(() => (window.plain.text = '3.14'));
  expect(await evaluate(() => window.plain.value)).toBe(3.14);
});

test('switching the unit back and forth keeps the angle exactly, however it was shown', async () => {
  await box('angle').fill('33');
  const toggle = () => evaluate(() => window.kit.keepValues([window.angle], () => (window.degrees = !window.degrees)));
  await toggle();
  expect(await box('angle').inputValue()).toBe('0.575959');
  await toggle();
  expect(await box('angle').inputValue()).toBe('33');
  expect(await evaluate(() => window.angle.value)).toBe((33 * Math.PI) / 180);
  // A text that does not read stays as it is.
  await box('angle').fill('abc');
  await toggle();
  expect(await box('angle').inputValue()).toBe('abc');
  await evaluate(() => (window.degrees = true));
});

test('readFields: the numbers, or null with each field that does not read marked and described', async () => {
  await box('plain').fill('1.5');
  await box('angle').fill('90');
  expect(await evaluate(() => window.kit.readFields([window.plain, window.angle], window.kit.translator('en')))).toEqual([
    1.5,
    Math.PI / 2,
  ]);
  await box('plain').fill('x');
  expect(await evaluate(() => window.kit.readFields([window.plain, window.angle], window.kit.translator('en')))).toBeNull();
  expect(await box('plain').getAttribute('aria-invalid')).toBe('true');
  const described = await box('plain').getAttribute('aria-describedby');
  expect(await page.textContent(`#${described}`)).toBe('not a number: x');
  expect(await box('angle').getAttribute('aria-invalid')).toBeNull();
  await box('plain').fill('1');
  await evaluate(() => window.kit.readFields([window.plain], window.kit.translator('en')));
  expect(await box('plain').getAttribute('aria-invalid')).toBeNull();
});
