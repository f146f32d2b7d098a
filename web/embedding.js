// embedding.html: every widget of lib/widgets.js, live as a <rotlab-widget>,
// with the iframe and the web-component code that put it into a course
// page. The code follows the live widget (its 'rotlab-state' events), so an
// author sets the widget up as the lecture needs and copies.
import './rotlab.js';
import { h, uniqueId } from './lib/dom.js';
import { missing, registerZh, translator } from './lib/i18n.js';
import { WIDGETS } from './lib/widgets.js';
import { ROTATION_KEYS, pairsOf, readHostSettings, snippetBlocks, snippets } from './lib/host.js';

registerZh({
  'Embedding RotLab': '嵌入 RotLab',
  'Every widget, live, with the code that puts it into a course page.': '所有组件的实时演示，以及把它放进课程网页的代码。',
  Language: '语言',
  'Page language': '页面语言',
  'Loading the rotation core…': '正在加载旋转内核……',
  'Two ways to put a widget into a page. The code under each widget follows what you do with it: set the widget up as your lecture needs it, then copy.':
    '有两种方式把组件放进网页。每个组件下面的代码会随你的操作更新：先把组件调成课堂需要的样子，再复制代码。',
  'iframe: embed.html#widget=<name>&<state>. The widget is isolated from your page. Include embed-resize.js once and each iframe takes the height of its widget (embed.html posts {type: "rotlab:size", height} to the page whenever its height changes). Without that script, these lines do the same:':
    'iframe：embed.html#widget=<名字>&<状态>。组件与你的网页相互隔离。引入一次 embed-resize.js，每个 iframe 就会自动取得组件的高度（embed.html 在高度变化时向网页发送 {type: "rotlab:size", height}）。不用这个脚本时，下面几行代码效果相同：',
  'Web component: load rotlab.js once as a module; then every <rotlab-widget name="…"> is one widget, with its own state and language. Its attributes are the widget\'s keys, with the same text as in a link, and:':
    'Web 组件：以模块方式引入一次 rotlab.js，之后每个 <rotlab-widget name="…"> 就是一个组件，各自有自己的状态和语言。它的属性就是组件的键，写法与链接中相同，另外还有：',
  Attribute: '属性',
  Meaning: '含义',
  'the widget: one of the names below (or an alias)': '组件：下面的名字之一（或别名）',
  'en or zh; without it, the language of the page around the element': 'en 或 zh；不写时用元素所在网页的语言',
  'wxyz or xyzw: how quaternions are shown and typed': 'wxyz 或 xyzw：四元数的显示和输入顺序',
  'light (default), dark, or auto (follows the system)': 'light（默认）、dark，或 auto（跟随系统）',
  'Each change of the widget fires a rotlab-state event (detail.state: [[key, value], …]); element.getState() gives the same. Changing an attribute sets the widget anew. From another site, serve these files with Access-Control-Allow-Origin (module scripts and the .wasm are loaded with CORS); iframes need nothing.':
    '组件每次变化都会触发 rotlab-state 事件（detail.state：[[键, 值], …]）；element.getState() 返回同样的内容。修改属性会按新值重新设置组件。从其他网站引用时，这些文件需要带 Access-Control-Allow-Origin 响应头（模块脚本和 .wasm 通过 CORS 加载）；iframe 则不需要。',
  'Keys: {keys}': '键：{keys}',
  'Aliases: {aliases}': '别名：{aliases}',
  "It follows a rotation, so it also takes the converter's keys: {keys}": '它显示一个旋转，所以也接受表示转换的键：{keys}',
  'no keys': '没有键',
  'Show it in an iframe': '在 iframe 中显示',
  'Hide the iframe': '隐藏 iframe',
  'Show {title} in an iframe': '在 iframe 中显示：{title}',
});

const app = document.getElementById('app');
// For the browser tests and the console: the widgets' names, aliases, keys.
window.rotlabWidgetList = WIDGETS.map(({ name, aliases = [], keys = null }) => ({ name, aliases, keys }));
// The English strings shown without Chinese so far (the tests want none).
window.rotlabMissing = missing;
const LISTENER = `<script>
  addEventListener('message', (e) => {
    if (e.data && e.data.type === 'rotlab:size')
      for (const f of document.querySelectorAll('iframe'))
        if (f.contentWindow === e.source) f.height = e.data.height;
  });
</script>`;

const params = new URLSearchParams(pairsOf(location.hash));
const browserLang = /^zh\b/i.test(navigator.language || '') ? 'zh' : 'en';
let lang = readHostSettings(
  (k) => params.get(k),
  (s) => s,
  { lang: browserLang },
).lang;
// What each live widget shows, kept when the language changes.
const states = new Map();

function intro(t) {
  const row = (name, meaning) => h('tr', {}, h('td', {}, h('code', { text: name })), h('td', { text: t(meaning) }));
  return h(
    'section',
    { class: 'embedding-intro' },
    h('p', {
      text: t(
        'Two ways to put a widget into a page. The code under each widget follows what you do with it: set the widget up as your lecture needs it, then copy.',
      ),
    }),
    h('p', {
      text: t(
        'iframe: embed.html#widget=<name>&<state>. The widget is isolated from your page. Include embed-resize.js once and each iframe takes the height of its widget (embed.html posts {type: "rotlab:size", height} to the page whenever its height changes). Without that script, these lines do the same:',
      ),
    }),
    h('pre', { class: 'snippet' }, h('code', { text: LISTENER })),
    h('p', {
      text: t(
        'Web component: load rotlab.js once as a module; then every <rotlab-widget name="…"> is one widget, with its own state and language. Its attributes are the widget\'s keys, with the same text as in a link, and:',
      ),
    }),
    h(
      'table',
      { class: 'attr-table' },
      h('thead', {}, h('tr', {}, h('th', { text: t('Attribute') }), h('th', { text: t('Meaning') }))),
      h(
        'tbody',
        {},
        row('name', 'the widget: one of the names below (or an alias)'),
        row('lang', 'en or zh; without it, the language of the page around the element'),
        row('order', 'wxyz or xyzw: how quaternions are shown and typed'),
        row('theme', 'light (default), dark, or auto (follows the system)'),
      ),
    ),
    h('p', {
      class: 'note',
      text: t(
        'Each change of the widget fires a rotlab-state event (detail.state: [[key, value], …]); element.getState() gives the same. Changing an attribute sets the widget anew. From another site, serve these files with Access-Control-Allow-Origin (module scripts and the .wasm are loaded with CORS); iframes need nothing.',
      ),
    }),
  );
}

// One widget: live, its keys, and its two snippets with Copy buttons.
function demo(entry, t) {
  const title = t(entry.title);
  let state = states.get(entry.name) || [];
  const live = h('rotlab-widget', { name: entry.name, lang });
  for (const [k, v] of state) if (/^[a-z][a-z0-9-]*$/.test(k.toLowerCase())) live.setAttribute(k.toLowerCase(), v);
  const status = h('p', { class: 'embed-status', role: 'status' });
  const blocks = snippetBlocks(t, title, status);
  const { code } = blocks;
  const keys = h('p', { class: 'note', text: t('Keys: {keys}', { keys: (entry.keys || []).join(', ') || t('no keys') }) });
  const extra = h('p', { class: 'note', hidden: true });
  const frameBox = h('div', { class: 'demo-iframe' });
  const frameId = uniqueId('frame');
  const frameButton = h('button', {
    type: 'button',
    'aria-expanded': 'false',
    'aria-controls': frameId,
    'aria-label': t('Show {title} in an iframe', { title }),
    text: t('Show it in an iframe'),
  });
  frameBox.id = frameId;
  const fill = () => {
    const base = new URL('./', location.href).href;
    const height = Math.ceil((live.getBoundingClientRect().height + 24) / 10) * 10 || 480;
    const s = snippets({ base, name: entry.name, title, pairs: state, lang, height, t });
    code.iframe.textContent = s.iframe;
    code.component.textContent = s.component;
    return s;
  };
  live.addEventListener('rotlab-state', (e) => {
    state = e.detail.state;
    states.set(entry.name, state);
    fill();
  });
  live.addEventListener('rotlab-ready', () => {
    const handle = live._rotlab && live._rotlab.handle;
    const follows = handle && typeof handle.mounted.show === 'function' && entry.name !== 'converter';
    extra.hidden = !follows;
    extra.textContent = follows
      ? t("It follows a rotation, so it also takes the converter's keys: {keys}", { keys: ROTATION_KEYS.join(', ') })
      : '';
    fill();
  });
  frameButton.addEventListener('click', () => {
    if (frameBox.firstChild) {
      frameBox.replaceChildren();
      frameButton.textContent = t('Show it in an iframe');
      frameButton.setAttribute('aria-expanded', 'false');
      return;
    }
    const s = fill();
    frameBox.append(h('iframe', { class: 'demo-frame', src: s.src, title: `RotLab: ${title}`, height: 480 }));
    frameButton.textContent = t('Hide the iframe');
    frameButton.setAttribute('aria-expanded', 'true');
  });
  const aliases =
    entry.aliases && entry.aliases.length
      ? h('p', { class: 'note', text: t('Aliases: {aliases}', { aliases: entry.aliases.join(', ') }) })
      : null;
  fill();
  return h(
    'section',
    { class: 'page-section', id: entry.name },
    h('div', { class: 'section-head' }, h('h2', {}, `${title} `, h('code', { text: entry.name })), frameButton),
    entry.blurb ? h('p', { class: 'blurb', text: t(entry.blurb) }) : null,
    h(
      'div',
      { class: 'demo-grid' },
      h('div', { class: 'demo-live' }, live, frameBox),
      h('div', { class: 'demo-code' }, keys, extra, aliases, blocks.iframe, blocks.component, status),
    ),
  );
}

function render() {
  const t = translator(lang);
  document.documentElement.lang = lang === 'zh' ? 'zh-CN' : 'en';
  document.title = t('Embedding RotLab');
  document.getElementById('heading').textContent = t('Embedding RotLab');
  document.getElementById('tagline').textContent = t('Every widget, live, with the code that puts it into a course page.');
  document.getElementById('lang-label').textContent = t('Language');
  const select = document.getElementById('lang');
  select.setAttribute('aria-label', t('Page language'));
  select.value = lang;
  app.replaceChildren(intro(t), ...WIDGETS.map((entry) => demo(entry, t)));
  history.replaceState(null, '', lang === 'en' ? location.pathname : '#lang=zh');
}

document.getElementById('lang').addEventListener('change', (e) => {
  lang = e.target.value === 'zh' ? 'zh' : 'en';
  render();
});
render();
document.body.dataset.ready = 'true';
