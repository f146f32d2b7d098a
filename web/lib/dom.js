// Small DOM helpers shared by the pages and the widget kit (web/kit/). Text
// is always set as text, never as markup: nothing a user types (or a URL
// carries) becomes HTML.
import { translateMessage } from './messages.js';

let uid = 0;
export function uniqueId(prefix) {
  uid += 1;
  return `${prefix}-${uid}`;
}

// h('div', {class: 'card', onclick: f}, child, 'text', ...)
export function h(tag, attrs = {}, ...children) {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === null || v === false) continue;
    if (k.startsWith('on') && typeof v === 'function') el.addEventListener(k.slice(2), v);
    else if (k === 'class') el.className = v;
    else if (k === 'text') el.textContent = v;
    else if (k in el && typeof v !== 'string') el[k] = v;
    else el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children.flat()) {
    if (c === null || c === undefined || c === false) continue;
    el.append(c instanceof Node ? c : document.createTextNode(String(c)));
  }
  return el;
}

// The message of an API error, without the function prefix a student does
// not need, in the language of t (lib/i18n.js translator; English without).
export function errorText(e, t) {
  return translateMessage(e, t);
}
