// Input fields. A field shows text and gives a number: `field.text` is what
// it shows (as typed, or a value rounded for display), `field.value` the
// number — the full-precision value last set, until the person edits that
// field, and from then on what its text reads as. So retyping a result the
// page showed, or switching the unit, never loses digits the page rounded
// away. Text is always set as text: nothing typed becomes markup.
import { h, uniqueId } from '../lib/dom.js';
import { translateMessage } from '../lib/messages.js';
import { XYZ, WXYZ } from './constants.js';
import { formatNumber } from './format.js';

// A text field with a label, an error message linked by aria-describedby,
// and aria-invalid while its text does not read. Its `value` is its text:
// the base of field(), and what the widgets not yet split into model and
// view still use.
export function textField(label, { value = '', size = 8, className = 'field', inputmode = 'text' } = {}) {
  const id = uniqueId('f');
  const msgId = `${id}-msg`;
  const input = h('input', { id, type: 'text', value, size, spellcheck: 'false', autocomplete: 'off', inputmode, 'aria-label': label });
  const message = h('span', { id: msgId, class: 'field-error', role: 'alert' });
  const setError = (text) => {
    if (text) {
      input.setAttribute('aria-invalid', 'true');
      input.setAttribute('aria-describedby', msgId);
    } else {
      input.removeAttribute('aria-invalid');
      input.removeAttribute('aria-describedby');
    }
    message.textContent = text || '';
  };
  return {
    el: h('span', { class: className }, input, message),
    input,
    get value() {
      return input.value;
    },
    set value(v) {
      input.value = v;
    },
    setError,
  };
}

// A field that gives a number. parse(text) → number (the core's parser,
// throwing its Error); show(number) → the text shown (rounded); text: the
// text it starts with.
export function field(label, { parse, show = (x) => formatNumber(x), text = '', ...options }) {
  const base = textField(label, { ...options, value: text });
  let exact = null; // the value set, while the person has not edited the field
  base.input.addEventListener('input', () => (exact = null));
  return {
    el: base.el,
    input: base.input,
    setError: base.setError,
    get text() {
      return base.input.value;
    },
    set text(s) {
      exact = null;
      base.input.value = String(s);
    },
    get value() {
      return exact !== null ? exact : parse(base.input.value);
    },
    set value(x) {
      exact = x;
      base.input.value = show(x);
    },
  };
}

// The numbers of fields, or null after marking every field that does not
// read with the core's message (in the language of t, lib/i18n.js).
export function readFields(fields, t) {
  let ok = true;
  const values = fields.map((f) => {
    try {
      const v = f.value;
      f.setError('');
      return v;
    } catch (e) {
      f.setError(translateMessage(e, t));
      ok = false;
      return 0;
    }
  });
  return ok ? values : null;
}

// What a change of unit does to angle fields: each one that reads keeps its
// value (read before `change`, in the old unit), shown again after it.
export function keepValues(fields, change) {
  const values = fields.map((f) => {
    try {
      return f.value;
    } catch {
      return null; // the field already says what is wrong; its text stays
    }
  });
  change();
  fields.forEach((f, i) => {
    if (values[i] !== null) f.value = values[i];
  });
}

// Three fields x, y, z: labelOf(c) their accessible names, texts the texts
// they start with, options those of field() (parse, show).
export const vectorFields = (labelOf, texts, options) => XYZ.map((c, i) => field(labelOf(c), { ...options, text: texts[i] }));

// A row of component fields (laid out by css/tools.css): labels, then
// inputs, then any error message across the whole row.
export function componentRow(fields, comps) {
  return h(
    'div',
    { class: `vec cols-${fields.length}` },
    fields.map((f, i) => h('label', { class: `cell col-${i + 1}` }, h('span', { class: 'comp', text: comps[i] }), f.el)),
  );
}

// Every edit of a field: update, then tell the host.
export function onEdit(fields, update, notify = () => {}) {
  for (const f of fields)
    f.input.addEventListener('input', () => {
      update();
      notify();
    });
}

// ---- Text fields of the widgets not yet split into model and view ----

// The texts of text fields read by parse, or null after marking every
// field that does not read.
export function readTextFields(fields, parse, t) {
  const reading = (f) => ({
    setError: f.setError,
    get value() {
      return parse(f.value);
    },
  });
  return readFields(fields.map(reading), t);
}

// Three text fields x, y, z, and four quaternion text fields keyed by
// component ({w, x, y, z} of texts).
export const textVectorFields = (labelOf, values) => XYZ.map((c, i) => textField(labelOf(c), { value: values[i] }));
export const textQuatFields = (labelOf, values) => Object.fromEntries(WXYZ.map((c) => [c, textField(labelOf(c), { value: values[c] })]));

// The row of quaternion fields {w, x, y, z} in the host's order.
export const quatRow = (fields, comps) =>
  componentRow(
    comps.map((c) => fields[c]),
    comps,
  );

// Marks a field with an error of the core (or of the page: error.own), in
// the language of t.
export function showError(f, error, t) {
  f.setError(error && error.own ? error.message : translateMessage(error, t));
}
