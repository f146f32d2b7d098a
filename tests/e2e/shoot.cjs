'use strict';
// Looks at the page: node tests/e2e/shoot.cjs <site-dir> <out.png> [width] [js-run-in-page]
// Builds nothing; serves <site-dir>, waits for the page, optionally runs the
// given JavaScript in it, then saves a full-page screenshot and prints any
// console errors.
const { serve } = require('../../scripts/serve.cjs');
const { launch, openPage } = require('./browser.cjs');

(async () => {
  const [dir, out = '/tmp/shot.png', width = '1280', script] = process.argv.slice(2);
  const server = await serve(dir, 0);
  const { context, close } = await launch();
  try {
    const { page, errors } = await openPage(context, `http://127.0.0.1:${server.address().port}/`);
    await page.setViewportSize({ width: Number(width), height: 900 });
    if (script) await page.evaluate(script);
    await page.waitForTimeout(500);
    await page.screenshot({ path: out, fullPage: true });
    console.log(errors.length ? `console errors: ${errors.join(' | ')}` : 'no console errors');
  } finally {
    await close();
    server.close();
  }
})();
