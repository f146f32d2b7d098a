'use strict';
// One catalogue of sentences, keyed by message code (wire/codes/*.cjs),
// English and Chinese side by side, one file per subject. Node's Error and
// warning `message`s are its English; the page renders the same templates
// in the reader's language.
const { fill, pick } = require('./format.cjs');

const SUBJECTS = {
  arguments: require('./arguments.cjs'),
  analysis: require('./analysis.cjs'),
  playground: require('./playground.cjs'),
  text: require('./text.cjs'),
  batch: require('./batch.cjs'),
  'rotation-text': require('./rotation-text.cjs'),
};

const LANGUAGES = ['en', 'zh'];

// code → {template: {en, zh}, phrases}
const CATALOGUE = {};
for (const subject of Object.values(SUBJECTS))
  for (const [code, template] of Object.entries(subject.templates)) CATALOGUE[code] = { template, phrases: subject.phrases || {} };

// The function's name that starts an Error's sentence ("quatFromMatrix: ");
// a page leaves it out, a student did not call the function.
const FUNCTION_PREFIX = /^\{function\}(: |：)/;

// The sentence of a message {code, params} in `lang` (English where the
// language has none); the code itself if the catalogue does not know it.
// options.withFunction false: without the leading function name.
function render(code, params, lang = 'en', options = {}) {
  const entry = CATALOGUE[code];
  if (!entry) return code;
  let text = pick(entry.template[lang] || entry.template.en, params);
  if (options.withFunction === false) text = text.replace(FUNCTION_PREFIX, '');
  return fill(text, params, lang, entry.phrases);
}

module.exports = { render, CATALOGUE, LANGUAGES };
