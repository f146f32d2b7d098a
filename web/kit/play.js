// A play/scrub control for a parameter t from 0 to 1: a slider, its value,
// and a Play/Pause button that sweeps t from 0 to 1 in sweepMs and starts
// again at 0. It computes nothing: onT(t) shows the widget at t (on every
// move of the slider and every animation frame), onRest() says that t
// changed and stands still (the slider let go, or Pause), when the host
// may hear of it.
import { h } from '../lib/dom.js';
import { registerZh } from '../lib/i18n.js';
import { formatNumber } from './format.js';

registerZh({ Play: '播放', Pause: '暂停' });

export function playControl(t, { label, value = 0, sweepMs = 4000, onT, onRest }) {
  const slider = h('input', { type: 'range', min: '0', max: '1', step: '0.01', value: String(value), 'aria-label': label });
  const shown = h('output', { class: 't-value' });
  const button = h('button', { type: 'button', class: 'play', text: t('Play') });
  const run = { t: value, playing: false, frame: 0, last: null };
  const show = (x) => {
    run.t = x;
    shown.textContent = formatNumber(x, 2);
  };
  const tick = (now) => {
    if (!run.playing) return;
    if (!slider.isConnected) return void (run.playing = false); // the widget is gone
    const dt = run.last === null ? 0 : (now - run.last) / sweepMs;
    run.last = now;
    show(run.t + dt > 1 ? 0 : run.t + dt);
    slider.value = String(run.t);
    onT(run.t);
    run.frame = requestAnimationFrame(tick);
  };
  const setPlaying = (on) => {
    run.playing = on;
    button.textContent = on ? t('Pause') : t('Play');
    button.setAttribute('aria-pressed', String(on));
    if (on) {
      run.last = null;
      run.frame = requestAnimationFrame(tick);
    } else {
      cancelAnimationFrame(run.frame);
      onRest();
    }
  };
  slider.addEventListener('input', () => {
    show(Number(slider.value));
    onT(run.t);
    onRest();
  });
  button.addEventListener('click', () => setPlaying(!run.playing));
  show(value);
  return {
    el: [h('label', { class: 't-control' }, 't ', slider, shown), button],
    get value() {
      return run.t;
    },
    stop() {
      run.playing = false;
      cancelAnimationFrame(run.frame);
    },
  };
}
