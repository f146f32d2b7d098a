// The playground page: loads the core and mounts every widget. Each widget is
// its own module, mountable on any element; this file only wires them.
import { loadRotLab } from './rotlab.js';
import { h } from './lib/dom.js';
import { WIDGETS } from './lib/widgets.js';
import { readLink, writeLink } from './lib/permalink.js';

function section(id, title, blurb) {
  const body = h('div', { class: 'section-body' });
  const el = h('section', { id, class: 'page-section' }, h('h2', { text: title }), blurb ? h('p', { class: 'blurb', text: blurb }) : null, body);
  return { el, body };
}

function setupTheme() {
  const button = document.getElementById('theme');
  // Storage may be blocked (a sandboxed iframe): then the choice is not kept.
  const store = {
    get: () => {
      try {
        return localStorage.getItem('rotlab-theme');
      } catch {
        return null;
      }
    },
    set: (v) => {
      try {
        localStorage.setItem('rotlab-theme', v);
      } catch {
        /* not kept */
      }
    },
  };
  const saved = store.get();
  if (saved) document.documentElement.dataset.theme = saved;
  button.addEventListener('click', () => {
    const dark = document.documentElement.dataset.theme
      ? document.documentElement.dataset.theme === 'dark'
      : matchMedia('(prefers-color-scheme: dark)').matches;
    document.documentElement.dataset.theme = dark ? 'light' : 'dark';
    store.set(document.documentElement.dataset.theme);
  });
}

// The converter's state lives in the URL fragment (lib/permalink.js): read
// on load, written on every change, and a button copies the link.
function setupPermalink(sectionEl, converter, rl, listeners) {
  const link = readLink(location.hash, rl);
  const note = h('p', { class: 'link-note', role: 'status' });
  const copy = h('button', { type: 'button', text: 'Copy link' });
  (sectionEl.querySelector('.blurb') || sectionEl.querySelector('h2')).after(h('div', { class: 'link-bar' }, copy, note));
  if (link.ignored.length) note.textContent = `Ignored from the link: ${link.ignored.join('; ')}.`;
  converter.applyLink(link);
  const update = () => history.replaceState(null, '', writeLink(converter.linkState));
  listeners.push(update);
  update();
  copy.addEventListener('click', async () => {
    try {
      await navigator.clipboard.writeText(location.href);
      note.textContent = 'Link copied: it reopens this rotation.';
    } catch {
      note.textContent = `Copy this link: ${location.href}`;
    }
  });
}

async function main() {
  setupTheme();
  const app = document.getElementById('app');
  const rl = await loadRotLab();
  app.replaceChildren();

  const [first, ...others] = WIDGETS;
  const conv = section(first.name, first.title, first.blurb);
  app.append(conv.el);
  const listeners = [];
  const converter = first.mount(conv.body, rl, { onChange: (a) => listeners.forEach((f) => f(a)) });
  setupPermalink(conv.el, converter, rl, listeners);

  // For the browser tests and the console: the mounted widgets.
  window.rotlabWidgets = { converter };
  for (const { mount, name: id, title, blurb } of others) {
    const s = section(id, title, blurb);
    app.append(s.el);
    const w = mount(s.body, rl, { converter });
    window.rotlabWidgets[id] = w;
    if (w && w.show) {
      listeners.push((a) => w.show(a));
      w.show(converter.analysis);
    }
  }
  document.body.dataset.ready = 'true';
}

main().catch((e) => {
  document.getElementById('app').replaceChildren(h('p', { class: 'fatal', text: `RotLab could not start: ${e.message}` }));
});
