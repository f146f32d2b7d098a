'use strict';
// The page (index.html) mounts each widget when its section comes near the
// viewport. For the tests that use widgets far below the fold: scroll
// through the page as a reader would, section by section, until every
// widget is mounted, then back to where the page was.
async function mountEverySection(page) {
  await page.evaluate(async () => {
    const y = window.scrollY;
    for (const s of document.querySelectorAll('section.page-section')) {
      const pending = () => s.querySelector('.section-body[data-pending]');
      if (!pending()) continue;
      s.scrollIntoView();
      await new Promise((resolve) => {
        const wait = () => (pending() ? setTimeout(wait, 10) : resolve());
        wait();
      });
    }
    window.scrollTo(0, y);
  });
}

module.exports = { mountEverySection };
