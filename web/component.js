// What <rotlab-widget> does (rotlab.js defines the element and loads this
// module when the first one connects):
//   <rotlab-widget name="between" a="1,0,0" b="0,0,1" lang="zh" order="xyzw" theme="dark">
// The widget is mounted inside the element's shadow root with the site's
// widget stylesheet (rotlab-widget.css next to this file), so neither the
// page's styles nor another element's state, ids or language reach it.
// Attributes are the widget's state keys with the same text as in a link;
// a bad or unknown one is named under the widget. Changing an attribute
// mounts the widget again: a state attribute from its new value; lang or
// order with what the user made of it.
import { loadRotLab } from './rotlab.js';
import { h } from './lib/dom.js';
import { missing, registerZh, translator } from './lib/i18n.js';
import { ROTATION_KEYS, failureText, findWidget, listText, mountWidget, readHostSettings, short, widgetNames } from './lib/host.js';

const STYLESHEET = new URL('rotlab-widget.css', import.meta.url).href;
// Attributes that are not the widget's state.
const NOT_STATE = /^(name|lang|order|class|id|style|slot|part|hidden|title|tabindex|dir|theme|is|on.*|data-.*|aria-.*)$/;

// The English strings shown without Chinese so far (the tests want none).
window.rotlabMissing = missing;

registerZh({
  'Set name= to one of: {names}.': '请把 name= 设为以下之一：{names}。',
});

// The element's state attributes as the widget's keys (HTML lowercases
// attribute names; keys are matched without case).
function stateOf(el, entry) {
  const keys = [...(entry.keys || []), ...ROTATION_KEYS];
  const params = new URLSearchParams();
  for (const { name, value } of el.attributes) {
    if (NOT_STATE.test(name)) continue;
    params.append(keys.find((k) => k.toLowerCase() === name) || name, value);
  }
  return params;
}

// The shadow root, its stylesheet (loaded once) and the box the widget goes in.
function shadow(el) {
  if (!el._rotlabShadow) {
    const root = el.shadowRoot || el.attachShadow({ mode: 'open' });
    const link = h('link', { rel: 'stylesheet', href: STYLESHEET });
    const box = h('div', { class: 'rotlab-root' });
    const loaded = new Promise((resolve) => {
      link.addEventListener('load', resolve);
      link.addEventListener('error', resolve);
    });
    root.replaceChildren(link, box);
    el._rotlabShadow = { box, loaded };
  }
  return el._rotlabShadow;
}

function unmount(s) {
  if (s.handle) s.handle.destroy();
  s.handle = null;
}

function settle(el, state) {
  el.dataset.state = state;
  el.dispatchEvent(new CustomEvent('rotlab-ready', { detail: { state } }));
}

// A name= that names no widget: what the names are, in the widget's place.
function showNoWidget(el, box, name, t) {
  const text =
    name === null || name === ''
      ? t('Set name= to one of: {names}.', { names: widgetNames() })
      : t('There is no widget named "{name}". Use one of: {names}.', { name: short(name), names: widgetNames() });
  box.replaceChildren(h('p', { class: 'fatal', role: 'alert', text }));
  settle(el, 'error');
}

export async function update(el, why) {
  const s = el._rotlab || (el._rotlab = { gen: 0, handle: null, signature: null, attrs: null, order: null });
  const gen = ++s.gen;
  if (!el.isConnected) {
    unmount(s);
    s.signature = null;
    return;
  }
  if (why.has('order')) s.order = null;
  const get = (k) => el.getAttribute(k);
  // Without a lang attribute the widget speaks the page's language.
  const around = el.parentElement && el.parentElement.closest('[lang]');
  const fallback = { lang: around ? around.getAttribute('lang') : 'en' };
  const t = translator(readHostSettings(get, (x) => x, fallback).lang);
  const settings = readHostSettings(get, t, fallback);
  if (s.order) settings.order = s.order;
  const name = el.getAttribute('name');
  const entry = findWidget(name);
  const attrs = entry ? stateOf(el, entry).toString() : '';
  const signature = JSON.stringify([entry && entry.name, settings.lang, settings.order, attrs]);
  if (s.signature === signature) return; // connected again as it was
  const { box, loaded } = shadow(el);
  if (!entry) {
    unmount(s);
    s.signature = signature;
    showNoWidget(el, box, name, t);
    return;
  }
  // Only the language or the order changed: keep what the user made of it.
  const keep = s.handle && s.handle.entry === entry && s.attrs === attrs;
  const state = keep ? new URLSearchParams(s.handle.state()) : new URLSearchParams(attrs);
  let rl, mount;
  try {
    [rl, mount] = await Promise.all([loadRotLab(), entry.load()]);
  } catch (e) {
    box.replaceChildren(
      h('p', { class: 'fatal', role: 'alert', text: t('RotLab could not start: {reason}', { reason: short(e.message, 300) }) }),
    );
    settle(el, 'error');
    return;
  }
  await loaded;
  if (gen !== s.gen) return; // a newer change is on its way
  unmount(s);
  s.signature = signature;
  s.attrs = attrs;
  const holder = h('div', { class: 'rotlab-widget-body' });
  const note = h('p', { class: 'link-note', role: 'status' });
  box.replaceChildren(holder, note);
  const changed = () => {
    if (s.handle) el.dispatchEvent(new CustomEvent('rotlab-state', { detail: { name: entry.name, state: s.handle.state() } }));
  };
  // The converter's own order switch: mount again in that order.
  const onOrder = (order) => {
    if (order === settings.order) return;
    s.order = order;
    update(el, new Set(['order-switch']));
  };
  try {
    s.handle = mountWidget(entry, mount, holder, rl, {
      lang: settings.lang,
      order: settings.order,
      state,
      onState: changed,
      onChange: changed,
      onOrder,
    });
  } catch (e) {
    holder.replaceChildren(h('p', { class: 'fatal', role: 'alert', text: failureText(e, t) }));
    settle(el, 'error');
    return;
  }
  const ignored = [...settings.ignored, ...s.handle.ignored];
  note.textContent = ignored.length && !keep ? t('Ignored attributes: {list}.', { list: listText(ignored, t) }) : '';
  settle(el, 'ready');
  changed();
}
