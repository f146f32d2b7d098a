// A bare host for the browser tests of the widget contract: one widget of
// lib/widgets.js (by name or alias) mounted with the contract's options
// from the fragment,
//   harness.html#widget=slerp&lang=zh&order=xyzw&theme=dark&from=XYZ:0,0,0
// lang, order and theme are the host's, the widget's own keys its state,
// and the other keys (the converter's) the rotation a widget that follows
// the page is shown. With &converter, a stand-in converter records what
// "Use in converter" sends. With &fault=<function>, the widget's core answers
// that function as the real core answers a bad argument (FAULTS), to reach the
// widget's error paths. What the widget reported, and the strings that had no
// Chinese, are in window.harness for the tests.
import { loadRotLab } from './rotlab.js';
import { missing } from '../../web/lib/i18n.js';
import { readLink } from '../../web/lib/permalink.js';
import { WIDGETS } from '../../web/lib/widgets.js';

// The core's own refusal, for paths no typed input reaches: interpolate as
// if the first end were the zero quaternion (ZERO_QUATERNION).
const FAULTS = {
  interpolate: (rl) => ({ ...rl, interpolate: (method, q0, ...rest) => rl.interpolate(method, { w: 0, x: 0, y: 0, z: 0 }, ...rest) }),
};

async function main() {
  const params = new URLSearchParams(location.hash.replace(/^#/, ''));
  const take = (key, fallback) => {
    const v = params.get(key);
    params.delete(key);
    return v === null ? fallback : v;
  };
  const name = take('widget', 'converter');
  const lang = take('lang', 'en');
  const order = take('order', 'wxyz');
  const theme = take('theme', '');
  if (theme) document.documentElement.dataset.theme = theme;
  const withConverter = take('converter', null) !== null;
  const fault = take('fault', null);
  const entry = WIDGETS.find((w) => w.name === name || (w.aliases || []).includes(name));
  const keys = entry.keys || [];
  const [rl, mount] = await Promise.all([loadRotLab(), entry.load()]);
  const calls = { state: 0, order: [], sent: [] };
  const converter = withConverter ? { setQuat: (q) => calls.sent.push(q) } : undefined;
  const mine = new URLSearchParams([...params].filter(([k]) => keys.includes(k)));
  const core = fault ? FAULTS[fault](rl) : rl;
  const mounted = mount(document.getElementById('app'), core, {
    lang,
    order,
    state: mine,
    converter,
    onState: () => (calls.state += 1),
    onOrder: (o) => calls.order.push(o),
  });
  if (mounted.show) {
    const rotation = new URLSearchParams([...params].filter(([k]) => !keys.includes(k)));
    if (order === 'xyzw') rotation.set('order', 'xyzw');
    const link = readLink(rotation.toString(), rl);
    if (link.input) mounted.show(rl.analyze(link.input, { seq: link.seq || 'XYZ' }));
  }
  window.harness = { entry: { name: entry.name, keys: entry.keys, aliases: entry.aliases }, mounted, calls, missing };
  document.body.dataset.ready = 'true';
}

main().catch((e) => {
  document.getElementById('app').textContent = `harness: ${e.message}`;
  document.body.dataset.ready = 'true';
});
