// A small line plot on a 2D canvas for curves over t: round-number ticks,
// several series, reference lines and a moving cursor. It draws the numbers it
// is given and computes none. The static part is drawn once into a cache, so
// moving the cursor every frame costs one image copy. Colours are the page's
// CSS variables, read at each full redraw, so a theme change needs redraw().
import { formatNumber } from './format.js';

const PAD = { left: 50, right: 16, top: 10, bottom: 26 };
const FONT = '11px system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';

// [lo, hi] around every finite value and every value of `include`, with a
// margin, and never empty.
export function paddedRange(values, { include = [], margin = 0.08 } = {}) {
  const finite = values.concat(include).filter(Number.isFinite);
  let lo = Math.min(...finite);
  let hi = Math.max(...finite);
  if (!finite.length) [lo, hi] = [0, 1];
  if (hi - lo < 1e-9) [lo, hi] = [lo - 0.5 * (Math.abs(lo) || 1), hi + 0.5 * (Math.abs(hi) || 1)];
  const m = (hi - lo) * margin;
  return [lo - m, hi + m];
}

// Ticks at 1, 2 or 5 times a power of ten, about `count` of them in [lo, hi].
function ticks(lo, hi, count) {
  const raw = (hi - lo) / count;
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 5, 10].map((f) => f * power).find((s) => s >= raw);
  // At least one decimal: formatNumber trims trailing zeros, and with none it would
  // trim an integer's own (100 → '1').
  const digits = Math.max(1, -Math.floor(Math.log10(step)));
  const out = [];
  for (let k = Math.ceil(lo / step); k * step <= hi; k++) out.push({ value: k * step, text: formatNumber(k * step, digits) });
  return out;
}

// The value of a series at x, on the straight segment the plot draws there.
function valueAt(s, x) {
  const n = s.xs.length;
  if (!n || x < s.xs[0] || x > s.xs[n - 1]) return NaN;
  let i = 1;
  while (i < n - 1 && s.xs[i] < x) i++;
  const x0 = s.xs[i - 1];
  const x1 = s.xs[i];
  const f = x1 > x0 ? (x - x0) / (x1 - x0) : 0;
  return s.ys[i - 1] + f * (s.ys[i] - s.ys[i - 1]);
}

// canvas: a <canvas> sized by CSS. Options: xRange, xLabel, yLabel.
// setData({series: [{xs, ys, color, width, dash}], yRange, refs: [y...]}),
// setCursor(x), redraw(), destroy().
export function linePlot(canvas, { xRange = [0, 1], xLabel = 't', yLabel = '' } = {}) {
  const cache = document.createElement('canvas');
  const p = { canvas, ctx: canvas.getContext('2d'), cache, cacheCtx: cache.getContext('2d'), xRange, xLabel, yLabel };
  Object.assign(p, { data: { series: [], yRange: [0, 1], refs: [] }, cursor: null, w: 0, hgt: 0, colors: {} });
  const redraw = () => {
    resize(p);
    readColors(p);
    drawBase(p);
    present(p);
  };
  const observer = typeof ResizeObserver === 'function' ? new ResizeObserver(redraw) : null;
  if (observer) observer.observe(canvas);
  return {
    setData(next) {
      p.data = { refs: [], ...next };
      redraw();
    },
    setCursor(x) {
      p.cursor = x;
      present(p);
    },
    redraw,
    destroy() {
      if (observer) observer.disconnect();
    },
  };
}

// A plot's page coordinates of x and y.
const sx = (p, x) => PAD.left + ((x - p.xRange[0]) / (p.xRange[1] - p.xRange[0])) * (p.w - PAD.left - PAD.right);
const sy = (p, y) => PAD.top + (1 - (y - p.data.yRange[0]) / (p.data.yRange[1] - p.data.yRange[0])) * (p.hgt - PAD.top - PAD.bottom);

function resize(p) {
  const dpr = Math.min(window.devicePixelRatio || 1, 2);
  p.w = p.canvas.clientWidth;
  p.hgt = p.canvas.clientHeight;
  for (const c of [p.canvas, p.cache]) {
    c.width = Math.max(1, Math.round(p.w * dpr));
    c.height = Math.max(1, Math.round(p.hgt * dpr));
  }
  for (const c of [p.ctx, p.cacheCtx]) c.setTransform(dpr, 0, 0, dpr, 0, 0);
}

function readColors(p) {
  const css = getComputedStyle(p.canvas);
  const v = (name, fallback) => css.getPropertyValue(name).trim() || fallback;
  p.colors = { ink: v('--ink', '#1d232a'), muted: v('--muted', '#5b6570'), line: v('--line', '#d9dcd6') };
}

// Grid lines and tick labels: y across the plot, x below it.
function drawTicks(p, c) {
  const { w, hgt, data } = p;
  c.textAlign = 'right';
  c.textBaseline = 'middle';
  for (const tk of ticks(data.yRange[0], data.yRange[1], Math.max(2, Math.floor((hgt - PAD.top - PAD.bottom) / 32)))) {
    const y = Math.round(sy(p, tk.value)) + 0.5;
    c.beginPath();
    c.moveTo(PAD.left, y);
    c.lineTo(w - PAD.right, y);
    c.stroke();
    c.fillText(tk.text, PAD.left - 5, y);
  }
  c.textAlign = 'center';
  c.textBaseline = 'top';
  for (const tk of ticks(p.xRange[0], p.xRange[1], Math.max(2, Math.floor((w - PAD.left - PAD.right) / 60)))) {
    const x = Math.round(sx(p, tk.value)) + 0.5;
    c.beginPath();
    c.moveTo(x, hgt - PAD.bottom);
    c.lineTo(x, hgt - PAD.bottom + 4);
    c.stroke();
    c.fillText(tk.text, x, hgt - PAD.bottom + 6);
  }
}

function drawAxes(p, c) {
  const { w, hgt, colors } = p;
  c.font = FONT;
  c.lineWidth = 1;
  c.strokeStyle = colors.line;
  c.fillStyle = colors.muted;
  drawTicks(p, c);
  c.strokeStyle = colors.muted;
  c.strokeRect(PAD.left + 0.5, PAD.top + 0.5, w - PAD.left - PAD.right - 1, hgt - PAD.top - PAD.bottom - 1);
  c.textAlign = 'left';
  c.textBaseline = 'middle';
  c.fillText(p.xLabel, w - PAD.right + 4, hgt - PAD.bottom);
  if (p.yLabel) {
    c.save();
    c.translate(11, PAD.top + (hgt - PAD.top - PAD.bottom) / 2);
    c.rotate(-Math.PI / 2);
    c.textAlign = 'center';
    c.textBaseline = 'middle';
    c.fillText(p.yLabel, 0, 0);
    c.restore();
  }
}

// One series as a line, broken where its values are not finite.
function drawLine(p, c, s) {
  c.strokeStyle = s.color;
  c.lineWidth = s.width || 1.5;
  c.setLineDash(s.dash || []);
  c.beginPath();
  let pen = false;
  s.xs.forEach((x, i) => {
    const y = s.ys[i];
    if (!Number.isFinite(y)) {
      pen = false;
      return;
    }
    if (pen) c.lineTo(sx(p, x), sy(p, y));
    else c.moveTo(sx(p, x), sy(p, y));
    pen = true;
  });
  c.stroke();
}

function drawSeries(p, c) {
  c.save();
  c.beginPath();
  c.rect(PAD.left, PAD.top, p.w - PAD.left - PAD.right, p.hgt - PAD.top - PAD.bottom);
  c.clip();
  c.lineJoin = 'round';
  for (const y of p.data.refs || []) {
    c.strokeStyle = p.colors.muted;
    c.lineWidth = 1;
    c.setLineDash([2, 3]);
    c.beginPath();
    c.moveTo(PAD.left, sy(p, y));
    c.lineTo(p.w - PAD.right, sy(p, y));
    c.stroke();
  }
  for (const s of p.data.series) drawLine(p, c, s);
  c.restore();
}

// The static part, drawn once into the cache.
function drawBase(p) {
  p.cacheCtx.clearRect(0, 0, p.w, p.hgt);
  if (p.w < PAD.left + PAD.right + 10 || p.hgt < PAD.top + PAD.bottom + 10) return;
  drawAxes(p, p.cacheCtx);
  drawSeries(p, p.cacheCtx);
}

// The cache, then the cursor and each series' dot on it.
function present(p) {
  const { ctx, canvas, w, hgt, cursor, data } = p;
  ctx.setTransform(1, 0, 0, 1, 0, 0);
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  ctx.drawImage(p.cache, 0, 0);
  const dpr = canvas.width / Math.max(1, w);
  ctx.setTransform(dpr, 0, 0, dpr, 0, 0);
  if (cursor === null || !Number.isFinite(cursor) || w === 0) return;
  const x = sx(p, cursor);
  ctx.strokeStyle = p.colors.ink;
  ctx.lineWidth = 1;
  ctx.setLineDash([]);
  ctx.beginPath();
  ctx.moveTo(x, PAD.top);
  ctx.lineTo(x, hgt - PAD.bottom);
  ctx.stroke();
  for (const s of data.series) {
    const y = valueAt(s, cursor);
    if (!Number.isFinite(y) || y < data.yRange[0] || y > data.yRange[1]) continue;
    ctx.fillStyle = s.color;
    ctx.beginPath();
    ctx.arc(x, sy(p, y), 3, 0, 2 * Math.PI);
    ctx.fill();
  }
}
