// The browser's ES module: `import { loadRotLab } from './rotlab.js'` gives
// the same API object as in Node, with the .wasm found next to this file,
// wherever the site is served from. Built into the site as rotlab.js.
//
// Loading it also defines <rotlab-widget name="slerp" from="…" lang="zh">,
// one widget in any page. Only the element's shell is here, so that
// `import { loadRotLab }` stays light: the widgets (three.js included) come
// from component.js next to this file when the first element connects.
import createRotLabCore from '../build/wasm/rotlab_core.js';
import { makeApi } from '../js/api.cjs';

let loading = null;

export function loadRotLab() {
  if (!loading) {
    const base = import.meta.url;
    loading = createRotLabCore({ locateFile: (file) => new URL(file, base).href }).then(makeApi);
    // A failed load (network, a missing .wasm) may be retried.
    loading.catch(() => {
      loading = null;
    });
  }
  return loading;
}

export default loadRotLab;

// Attributes that are the page's, not the widget's: they never remount it.
const PAGE_ATTRIBUTE = /^(class|id|style|slot|part|hidden|title|tabindex|dir|theme|is|on.*|data-.*|aria-.*)$/;

// The one message this light module shows itself (component.js, which holds
// the translations, is what failed to load), in the element's language or
// that of the page around it.
function loadFailed(el) {
  const around = el.closest('[lang]');
  const lang = around ? around.getAttribute('lang') : '';
  return /^zh\b/i.test(lang) ? 'RotLab 无法加载：' : 'RotLab could not load: ';
}

function defineElement() {
  class RotLabWidget extends HTMLElement {
    // name, lang and order here; the widget's own keys (from="…") are any
    // other attribute, watched by a MutationObserver since the list of keys
    // comes with the widgets.
    static get observedAttributes() {
      return ['name', 'lang', 'order'];
    }

    connectedCallback() {
      if (!this._observer)
        this._observer = new MutationObserver((records) => {
          if (records.some((r) => !PAGE_ATTRIBUTE.test(r.attributeName) && !RotLabWidget.observedAttributes.includes(r.attributeName)))
            this._update('state');
        });
      this._observer.observe(this, { attributes: true });
      this._update('connect');
    }

    disconnectedCallback() {
      if (this._observer) this._observer.disconnect();
      this._update('disconnect');
    }

    attributeChangedCallback(name, before, after) {
      if (this.isConnected && before !== after) this._update(name);
    }

    // The widget's state as [[key, value], ...]: the attributes that reopen
    // what it shows now (also sent with every change as a 'rotlab-state' event).
    getState() {
      return this._rotlab && this._rotlab.handle ? this._rotlab.handle.state() : [];
    }

    // Changes within one task are handled together, after it.
    _update(why) {
      this._why = this._why || new Set();
      this._why.add(why);
      if (this._queued) return;
      this._queued = true;
      queueMicrotask(() => {
        this._queued = false;
        const reasons = this._why;
        this._why = new Set();
        import('./component.js')
          .then((m) => m.update(this, reasons))
          .catch((e) => {
            const root = this.shadowRoot || this.attachShadow({ mode: 'open' });
            const p = document.createElement('p');
            p.setAttribute('role', 'alert');
            p.textContent = `${loadFailed(this)}${e && e.message ? e.message : e}`;
            root.replaceChildren(p);
          });
      });
    }
  }
  customElements.define('rotlab-widget', RotLabWidget);
}

if (typeof customElements !== 'undefined' && typeof HTMLElement !== 'undefined' && !customElements.get('rotlab-widget')) defineElement();
