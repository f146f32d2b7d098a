// Controls above a widget's cards (the unit of its angles), and how a view
// follows its fields and controls.
import { h } from '../lib/dom.js';
import { registerZh } from '../lib/i18n.js';
import { angleSettingText } from './format.js';
import { keepValues, readTextFields } from './fields.js';

registerZh({ Degrees: '角度制' });

// The unit toggle: a checkbox "Degrees"; ariaLabel names whose it is (a page
// holds many, and each control's name must be its own).
export function unitToggle(t, ariaLabel, degrees) {
  const input = h('input', { type: 'checkbox', checked: degrees, 'aria-label': ariaLabel });
  return { input, el: h('label', {}, input, ' ', t('Degrees')) };
}

// A view's life: update() after every edit of a field and once at the
// start; on a change of unit, state.degrees follows, the angle fields keep
// their values (shown in the new unit) and redraw() shows the result again;
// after each, the host hears of a change of getState() (kit/state.js
// widgetState changed).
export function follow(cfg, { fields, unit, angleFields = [], state, update, redraw, getState }) {
  const step = () => {
    update();
    cfg.changed(getState());
  };
  for (const f of fields) f.input.addEventListener('input', step);
  unit.input.addEventListener('change', () => {
    keepValues(angleFields, () => (state.degrees = unit.input.checked));
    redraw();
    cfg.changed(getState());
  });
  step();
}

// ---- For the widgets not yet split into model and view ----

// Toggling the unit: state.degrees follows, the last result is shown again.
export function redrawOnToggle(toggle, state, render, notify) {
  toggle.input.addEventListener('change', () => {
    state.degrees = toggle.input.checked;
    if (state.last) render();
    notify();
  });
}

// Toggling the unit of angle text fields: each set of fields that reads
// keeps its angles, written again in the new unit (state.degrees follows).
export function retypeOnToggle(rl, t, toggle, state, fieldSets) {
  const unit = () => (state.degrees ? 'deg' : 'rad');
  const typed = fieldSets.map((fs) => readTextFields(fs, (x) => rl.parseAngle(x, unit()), t));
  state.degrees = toggle.input.checked;
  fieldSets.forEach((fs, i) => {
    if (typed[i]) fs.forEach((f, j) => (f.value = angleSettingText(typed[i][j], state.degrees)));
  });
}
