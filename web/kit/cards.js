// The layout every widget shares (css/tools.css, css/lecture.css): its
// controls above, its cards below; a card is a titled section of fields,
// result lists (term and value pairs), notes and drawings.
import { h } from '../lib/dom.js';
import { formatNumber, PRECISION } from './format.js';

// The widget's root: <div class="widget tool tool-NAME">.
export const widgetLayout = (name, controls, cards) =>
  h('div', { class: `widget tool tool-${name}` }, h('div', { class: 'controls' }, controls), h('div', { class: 'cards' }, cards));

export const card = (title, ...children) => h('section', { class: 'card' }, h('h3', { text: title }), ...children);
export const note = (text) => h('p', { class: 'note', text });
export const groupLabel = (text) => h('p', { class: 'group-label', text });

// A result list, and one term and its value in it.
export const results = (...pairs) => h('dl', { class: 'results' }, ...pairs);
export const pair = (term, value) => h('div', { class: 'pair' }, h('dt', {}, term), h('dd', {}, value));

// Empty <code> outputs by name, for the values of a result list.
export const outputs = (...keys) => Object.fromEntries(keys.map((k) => [k, h('code')]));

// A sentence about the case a result is in (data-case for the stylesheet
// and the tests); verdict: the same for a yes/no answer.
export const caseNote = () => h('p', { class: 'case', role: 'status' });
export const verdictNote = () => h('p', { class: 'verdict', role: 'status' });

// Sets a case note's text and data-case.
export function showCase(el, [kind, text]) {
  el.dataset.case = kind;
  el.textContent = text;
}

// A 3 × 3 matrix as a block of numbers, row by row (css/tools.css .mat).
export const matBlock = (m, decimals = PRECISION.component) =>
  h(
    'div',
    { class: 'mat' },
    m.flat().map((x) => h('code', { text: formatNumber(x, decimals) })),
  );

// What a widget's mount returns to its host (lib/widgets.js, the contract):
// its element, what it ignored from its settings, getState, destroy.
export const mounted = (el, { ignored }, getState) => ({
  el,
  ignored,
  getState,
  destroy() {
    el.remove();
  },
});
