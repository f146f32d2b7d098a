// One widget with no page chrome, for an iframe in a course page:
//   embed.html#widget=gimbal&euler=XYZ:0,90,0&deg&lang=zh&order=xyzw
// The fragment is data: the widget's name is looked up in the list (aliases
// too: widget=slerp), the state goes to the widget, and whatever is not used
// is named. The fragment follows every change, so a student can copy it
// ("Copy link"), and an edited fragment opens what it says;
// the page posts its height to the parent ({type: 'rotlab:size', height}),
// which embed-resize.js applies to the iframe.
import { loadRotLab } from './rotlab.js';
import { h } from './lib/dom.js';
import { missing, registerZh, translator } from './lib/i18n.js';
import { WIDGETS } from './lib/widgets.js';
import { failureText, findWidget, listText, mountWidget, pairsOf, readHostSettings, short, widgetNames, writePairs } from './lib/host.js';

const app = document.getElementById('app');
let t = translator('en');
// For the browser tests and the console: the widgets' names, aliases, keys.
window.rotlabWidgetList = WIDGETS.map(({ name, aliases = [], keys = null }) => ({ name, aliases, keys }));
// The English strings shown without Chinese so far (the tests want none).
window.rotlabMissing = missing;

registerZh({
  'Copy link': '复制链接',
  'Link copied: it reopens this widget as it is now.': '链接已复制：打开它就能恢复这个组件现在的样子。',
  'Copy this link:': '请复制这个链接：',
  'The link to this widget': '这个组件的链接',
});

// Tells the parent page the height of the content, whenever it changes.
function postSize() {
  if (window.parent === window) return;
  let last = 0;
  const send = () => {
    const height = Math.ceil(app.getBoundingClientRect().height);
    if (height === last) return;
    last = height;
    window.parent.postMessage({ type: 'rotlab:size', height }, '*');
  };
  new ResizeObserver(send).observe(app);
  send();
}

let written = null; // the fragment this page wrote last (not an edit by hand)
let rlPromise = null;
let current = null; // the mounted widget of the fragment shown

// "Copy link": the embed link itself, which reopens exactly what is shown.
// Where the clipboard is denied, the link is shown selected, to copy by hand.
function copyLink() {
  const note = h('span', { class: 'copy-note', role: 'status' });
  const text = h('input', { type: 'text', class: 'copy-text', readonly: true, hidden: true, 'aria-label': t('The link to this widget') });
  const button = h('button', { type: 'button', class: 'copy-link', text: t('Copy link') });
  button.addEventListener('click', async () => {
    const url = location.href;
    try {
      await navigator.clipboard.writeText(url);
      text.hidden = true;
      note.textContent = t('Link copied: it reopens this widget as it is now.');
    } catch {
      note.textContent = t('Copy this link:');
      text.value = url;
      text.hidden = false;
      text.focus();
      text.select();
    }
  });
  return h('div', { class: 'embed-copy' }, button, note, text);
}

// Opens the widget the fragment names, with its state: on load and when the
// fragment is edited by hand (hashchange).
async function open(hash) {
  const params = new URLSearchParams(pairsOf(hash));
  const get = (k) => params.get(k);
  const settings = readHostSettings(get, translator(readHostSettings(get, (s) => s).lang));
  t = translator(settings.lang);
  if (current) current.destroy();
  current = null;
  app.replaceChildren();
  document.documentElement.lang = t.lang === 'zh' ? 'zh-CN' : 'en';
  const theme = params.get('theme');
  if (theme === 'dark' || theme === 'light') document.documentElement.dataset.theme = theme;
  else delete document.documentElement.dataset.theme;

  const name = params.has('widget') ? params.get('widget') : 'converter';
  const entry = findWidget(name);
  if (!entry) {
    app.append(
      h('p', {
        class: 'fatal',
        role: 'alert',
        text: t('There is no widget named "{name}". Use one of: {names}.', { name: short(name), names: widgetNames() }),
      }),
    );
    return;
  }
  document.title = `RotLab: ${t(entry.title)}`;
  if (!rlPromise) rlPromise = loadRotLab();
  // The core and the widget's module load side by side.
  const [rl, mountEntry] = await Promise.all([rlPromise, entry.load()]);
  for (const k of ['widget', 'lang', 'order', 'theme']) params.delete(k);

  const note = h('p', { class: 'link-note', role: 'status' });
  const holder = h('div', { class: 'embed-widget' });
  app.append(holder, copyLink(), note);
  let handle = null;
  let order = settings.order;

  const write = () => {
    const host = [['widget', name]];
    if (settings.lang !== 'en') host.push(['lang', settings.lang]);
    if (order !== 'wxyz') host.push(['order', order]);
    if (theme === 'dark' || theme === 'light') host.push(['theme', theme]);
    written = `#${writePairs([...host, ...(handle ? handle.state() : [])])}`;
    history.replaceState(null, '', written);
  };
  const mount = (state, first) => {
    if (handle) handle.destroy();
    handle = null;
    holder.replaceChildren();
    try {
      handle = mountWidget(entry, mountEntry, holder, rl, { lang: settings.lang, order, state, onState: write, onChange: write, onOrder });
    } catch (e) {
      holder.replaceChildren(h('p', { class: 'fatal', role: 'alert', text: failureText(e, t) }));
      return;
    }
    window.rotlabWidgets = { [entry.name]: handle.mounted };
    if (first) {
      const ignored = [...settings.ignored, ...handle.ignored];
      note.textContent = ignored.length ? t('Ignored from the link: {list}.', { list: listText(ignored, t) }) : '';
    }
    write();
  };
  // The converter's own order switch: mount again in that order.
  function onOrder(o) {
    if (o === order) return;
    const state = new URLSearchParams(handle ? handle.state() : []);
    order = o;
    mount(state, false);
  }
  mount(params, true);
  current = { destroy: () => handle && handle.destroy() };
}

async function main() {
  postSize();
  window.addEventListener('hashchange', () => {
    if (location.hash === written) return;
    document.body.dataset.ready = 'false';
    open(location.hash)
      .catch(fail)
      .finally(() => (document.body.dataset.ready = 'true'));
  });
  await open(location.hash);
  document.body.dataset.ready = 'true';
}

function fail(e) {
  app.replaceChildren(h('p', { class: 'fatal', text: t('RotLab could not start: {reason}', { reason: short(e.message, 300) }) }));
  document.body.dataset.ready = 'true';
}

main().catch(fail);
