// The plot panel: one curve over the whole run with a playhead, on a 2D canvas. The curve is
// drawn once per selection into an offscreen canvas; each frame only copies it and draws the
// playhead, so long runs stay smooth.

export class PlotPanel {
  constructor(canvas, time) {
    this.canvas = canvas;
    this.time = time;
    this.background = document.createElement('canvas');
    this.values = null;
    this.label = '';
    this.unit = '';
    this.margin = { left: 60, right: 8, top: 14, bottom: 22 };
  }

  resize() {
    const ratio = window.devicePixelRatio || 1;
    const w = Math.max(1, Math.round(this.canvas.clientWidth * ratio));
    const h = Math.max(1, Math.round(this.canvas.clientHeight * ratio));
    this.canvas.width = this.background.width = w;
    this.canvas.height = this.background.height = h;
    this.ratio = ratio;
    this.drawBackground();
  }

  show(values, label, unit) {
    this.values = values;
    this.label = label;
    this.unit = unit;
    this.drawBackground();
  }

  x(t) {
    const m = this.margin;
    const t0 = this.time[0];
    const t1 = this.time[this.time.length - 1];
    const w = this.canvas.width / this.ratio - m.left - m.right;
    return m.left + (t1 > t0 ? (t - t0) / (t1 - t0) : 0) * w;
  }

  drawBackground() {
    const g = this.background.getContext('2d');
    const { width, height } = this.background;
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.clearRect(0, 0, width, height);
    if (!this.values) return;
    g.scale(this.ratio, this.ratio);
    const w = width / this.ratio;
    const h = height / this.ratio;
    const m = this.margin;
    let lo = Infinity;
    let hi = -Infinity;
    for (const v of this.values) {
      if (v < lo) lo = v;
      if (v > hi) hi = v;
    }
    // A flat curve (round-off only) gets a unit-wide axis instead of one of 1e-19.
    if (!(hi - lo > 1e-9 * Math.max(1, Math.abs(hi), Math.abs(lo)))) {
      lo -= 1;
      hi += 1;
    }
    const pad = 0.05 * (hi - lo);
    lo -= pad;
    hi += pad;
    this.range = [lo, hi];
    const y = (v) => m.top + (1 - (v - lo) / (hi - lo)) * (h - m.top - m.bottom);
    g.font = '11px system-ui, sans-serif';
    g.fillStyle = '#333';
    g.strokeStyle = '#bbb';
    g.lineWidth = 1;
    g.strokeRect(m.left, m.top, w - m.left - m.right, h - m.top - m.bottom);
    g.textAlign = 'right';
    g.textBaseline = 'middle';
    for (const v of [lo + pad, (lo + hi) / 2, hi - pad]) {
      g.fillText(formatNumber(v), m.left - 4, y(v));
    }
    g.textAlign = 'center';
    g.textBaseline = 'top';
    const t0 = this.time[0];
    const t1 = this.time[this.time.length - 1];
    for (const t of [t0, (t0 + t1) / 2, t1]) g.fillText(`${formatNumber(t)} s`, this.x(t), h - m.bottom + 4);
    g.textAlign = 'left';
    g.fillText(`${this.label} [${this.unit}]`, m.left, 1);
    g.strokeStyle = '#1f6fd0';
    g.lineWidth = 1.5;
    g.beginPath();
    // At most ~2 points per pixel column: min and max of the samples in it.
    const n = this.values.length;
    const columns = Math.max(1, Math.floor(w - m.left - m.right));
    const perColumn = Math.max(1, Math.floor(n / columns));
    for (let i = 0; i < n; i += perColumn) {
      let cmin = this.values[i];
      let cmax = cmin;
      for (let k = i; k < Math.min(n, i + perColumn); k++) {
        cmin = Math.min(cmin, this.values[k]);
        cmax = Math.max(cmax, this.values[k]);
      }
      const px = this.x(this.time[i]);
      if (i === 0) g.moveTo(px, y(this.values[0]));
      g.lineTo(px, y(cmin));
      if (cmax !== cmin) g.lineTo(px, y(cmax));
    }
    g.stroke();
  }

  draw(t) {
    const g = this.canvas.getContext('2d');
    g.setTransform(1, 0, 0, 1, 0, 0);
    g.clearRect(0, 0, this.canvas.width, this.canvas.height);
    g.drawImage(this.background, 0, 0);
    if (!this.values) return;
    g.scale(this.ratio, this.ratio);
    const px = this.x(t);
    g.strokeStyle = '#d03a1f';
    g.lineWidth = 1.5;
    g.beginPath();
    g.moveTo(px, this.margin.top);
    g.lineTo(px, this.canvas.height / this.ratio - this.margin.bottom);
    g.stroke();
  }
}

export function formatNumber(v) {
  const a = Math.abs(v);
  if (a !== 0 && (a < 1e-3 || a >= 1e5)) return v.toExponential(2);
  return Number(v.toPrecision(4)).toString();
}
