// The core's messages in the reader's language. Errors and warnings carry
// a code and params (contract v1.2); the sentences are the one catalogue's
// (js/messages/), the same templates Node's English messages come from.
import messages from '../../js/messages/index.cjs';

const { render } = messages;

// parseRotation's argument is named `text` in the API; on the page it is
// whatever the reader typed, pasted or put in a link: "the input".
const TEXT_ARGUMENT = { en: 'the input', zh: '输入' };
function pageParams(params, lang) {
  if (params.function !== 'parseRotation' || params.argument !== 'text') return params;
  return { ...params, argument: TEXT_ARGUMENT[lang] || TEXT_ARGUMENT.en };
}

// The sentence of an Error thrown by rl (without the function's name, which
// a student did not call), in the language of t; an Error the page made
// itself is shown as it is (it is in the reader's language already).
export function translateMessage(e, t) {
  const lang = (t && t.lang) || 'en';
  if (e && typeof e === 'object' && typeof e.code === 'string' && e.params)
    return render(e.code, pageParams(e.params, lang), lang, { withFunction: false });
  return String(e && e.message !== undefined ? e.message : e);
}

// The sentence of a warning {code, params, message} in the language of t.
export function translateWarning(w, t) {
  return render(w.code, w.params, (t && t.lang) || 'en');
}
