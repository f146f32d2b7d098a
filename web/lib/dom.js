// Small DOM helpers shared by the widgets. Text is always set as text, never
// as markup: nothing a user types (or a URL carries) becomes HTML.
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

// A number for display: never NaN or Infinity, no -0, no 6e-17 noise.
export function fmt(x, digits = 6) {
  if (typeof x !== 'number' || !Number.isFinite(x)) return '—';
  if (Math.abs(x) < 0.5 * 10 ** -digits) return '0';
  let s = x.toFixed(digits);
  if (s.includes('.')) s = s.replace(/0+$/, '').replace(/\.$/, '');
  return s === '-0' ? '0' : s;
}

export const RAD_TO_DEG = 180 / Math.PI;

// A text field with a label, an error message linked by aria-describedby,
// and aria-invalid while its text does not parse.
export function field(label, { value = '', size = 8, className = 'field', inputmode = 'text' } = {}) {
  const id = uniqueId('f');
  const msgId = `${id}-msg`;
  const input = h('input', {
    id,
    type: 'text',
    value,
    size,
    spellcheck: 'false',
    autocomplete: 'off',
    inputmode,
    'aria-label': label,
  });
  const message = h('span', { id: msgId, class: 'field-error', role: 'alert' });
  const wrap = h('span', { class: className }, input, message);
  return {
    el: wrap,
    input,
    get value() {
      return input.value;
    },
    set value(v) {
      input.value = v;
    },
    setError(text) {
      if (text) {
        input.setAttribute('aria-invalid', 'true');
        input.setAttribute('aria-describedby', msgId);
        message.textContent = text;
      } else {
        input.removeAttribute('aria-invalid');
        input.removeAttribute('aria-describedby');
        message.textContent = '';
      }
    },
  };
}

// The message of an API error, without the function prefix a student does
// not need, in the language of t (lib/i18n.js translator; English without).
export function errorText(e, t) {
  return translateMessage(e, t);
}

// The parsed values of fields, or null after marking every field that does
// not parse with the core's message (in the language of t).
export function readFields(fields, parse, t) {
  let ok = true;
  const values = fields.map((f) => {
    try {
      const v = parse(f.value);
      f.setError('');
      return v;
    } catch (e) {
      f.setError(errorText(e, t));
      ok = false;
      return 0;
    }
  });
  return ok ? values : null;
}

// A row of component fields (laid out by css/tools.css): labels, then
// inputs, then any error message across the whole row.
export function componentRow(fields, comps) {
  return h(
    'div',
    { class: `vec cols-${fields.length}` },
    fields.map((f, i) => h('label', { class: `cell col-${i + 1}` }, h('span', { class: 'comp', text: comps[i] }), f.el)),
  );
}

// (x, y, z) for display.
export const fmtVec = (v, digits = 4) => `(${v.map((x) => fmt(x, digits)).join(', ')})`;
