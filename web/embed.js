// One widget with no page chrome, for an iframe in a course page:
//   embed.html#widget=gimbal&euler=XYZ:0,90,0&deg
// The fragment is data: the widget's name is looked up in the list, the
// rotation read by the core's parsers (lib/permalink.js), and anything else
// is ignored and named.
import { loadRotLab } from './rotlab.js';
import { h } from './lib/dom.js';
import { readLink } from './lib/permalink.js';
import { WIDGETS } from './lib/widgets.js';

async function main() {
  const app = document.getElementById('app');
  const params = new URLSearchParams(location.hash.replace(/^#/, ''));
  const name = params.get('widget') || 'converter';
  const widget = WIDGETS.find((w) => w.name === name);
  if (!widget) {
    app.append(h('p', { class: 'fatal', text: `There is no widget of that name. Use #widget= one of: ${WIDGETS.map((w) => w.name).join(', ')}.` }));
    document.body.dataset.ready = 'true';
    return;
  }
  const rl = await loadRotLab();
  params.delete('widget');
  const link = readLink(params.toString(), rl);
  const note = h('p', { class: 'link-note', role: 'status' });
  if (link.ignored.length) note.textContent = `Ignored from the link: ${link.ignored.join('; ')}.`;
  const mounted = widget.mount(app, rl, {});
  app.append(note);
  if (mounted && mounted.applyLink) mounted.applyLink(link);
  else if (mounted && mounted.show && link.input) mounted.show(rl.analyze(link.input, { seq: link.seq || 'XYZ' }));
  window.rotlabWidgets = { [name]: mounted };
  document.body.dataset.ready = 'true';
}

main().catch((e) => {
  document.getElementById('app').replaceChildren(h('p', { class: 'fatal', text: `RotLab could not start: ${e.message}` }));
  document.body.dataset.ready = 'true';
});
