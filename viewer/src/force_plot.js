// The small plot of the six leg forces over the run, with a cursor at the current time; a click or a
// drag on it seeks.
export const LEG_COLOURS = ['#e6194b', '#f58231', '#ffe119', '#3cb44b', '#42d4f4', '#911eb4'];

const PAD = { left: 52, right: 10, top: 18, bottom: 24 };

function niceRange(values) {
  let min = Infinity;
  let max = -Infinity;
  for (const v of values) if (Number.isFinite(v)) { min = Math.min(min, v); max = Math.max(max, v); }
  if (!(max > min)) { min -= 1; max += 1; }
  const margin = 0.05 * (max - min);
  return { min: min - margin, max: max + margin };
}

export class ForcePlot {
  constructor(canvas, data, onSeek) {
    this.canvas = canvas;
    this.data = data;
    const ratio = window.devicePixelRatio || 1;
    this.width = canvas.clientWidth;
    this.height = canvas.clientHeight;
    canvas.width = this.width * ratio;
    canvas.height = this.height * ratio;
    this.context = canvas.getContext('2d');
    this.context.scale(ratio, ratio);
    this.t0 = data.time(0);
    this.t1 = data.time(data.frameCount - 1);
    this.range = niceRange(data.allForces);
    this.background = this.drawCurves();
    const seek = (event) => {
      const box = canvas.getBoundingClientRect();
      const fraction = (event.clientX - box.left - PAD.left) / (this.width - PAD.left - PAD.right);
      onSeek(this.t0 + Math.min(1, Math.max(0, fraction)) * (this.t1 - this.t0));
    };
    canvas.addEventListener('pointerdown', (event) => { canvas.setPointerCapture(event.pointerId); seek(event); });
    canvas.addEventListener('pointermove', (event) => { if (event.buttons) seek(event); });
  }

  x(t) {
    const span = this.t1 > this.t0 ? this.t1 - this.t0 : 1;
    return PAD.left + ((t - this.t0) / span) * (this.width - PAD.left - PAD.right);
  }

  y(f) {
    return PAD.top + ((this.range.max - f) / (this.range.max - this.range.min)) * (this.height - PAD.top - PAD.bottom);
  }

  drawCurves() {
    const c = this.context;
    c.clearRect(0, 0, this.width, this.height);
    c.fillStyle = 'rgba(20, 22, 28, 0.85)';
    c.fillRect(0, 0, this.width, this.height);
    c.strokeStyle = '#555';
    c.strokeRect(PAD.left, PAD.top, this.width - PAD.left - PAD.right, this.height - PAD.top - PAD.bottom);
    c.fillStyle = '#ccc';
    c.font = '11px sans-serif';
    c.textAlign = 'right';
    for (const f of [this.range.min, (this.range.min + this.range.max) / 2, this.range.max]) {
      c.fillText(f.toFixed(0), PAD.left - 4, this.y(f) + 4);
    }
    c.textAlign = 'center';
    c.fillText(`${this.t0.toFixed(0)} s`, PAD.left, this.height - 8);
    c.fillText(`t (s)`, (PAD.left + this.width - PAD.right) / 2, this.height - 8);
    c.fillText(`${this.t1.toFixed(1)} s`, this.width - PAD.right - 12, this.height - 8);
    c.textAlign = 'left';
    c.fillText('leg forces F (N)', PAD.left, 12);
    // At most ~2 points per pixel column: the shape stays, the drawing stays cheap.
    const step = Math.max(1, Math.floor(this.data.frameCount / (2 * this.width)));
    for (let leg = 0; leg < 6; ++leg) {
      c.strokeStyle = LEG_COLOURS[leg];
      c.lineWidth = 1;
      c.beginPath();
      for (let k = 0; k < this.data.frameCount; k += step) {
        const f = this.data.allForces[6 * k + leg];
        if (k === 0) c.moveTo(this.x(this.data.time(k)), this.y(f));
        else c.lineTo(this.x(this.data.time(k)), this.y(f));
      }
      c.stroke();
      c.fillStyle = LEG_COLOURS[leg];
      c.fillText(`F${leg + 1}`, this.width - PAD.right - 6 * 22 + 22 * leg, 12);
    }
    return c.getImageData(0, 0, this.canvas.width, this.canvas.height);
  }

  showCursor(t) {
    const c = this.context;
    c.putImageData(this.background, 0, 0);
    const x = this.x(t);
    c.strokeStyle = '#ffffff';
    c.lineWidth = 1.5;
    c.beginPath();
    c.moveTo(x, PAD.top);
    c.lineTo(x, this.height - PAD.bottom);
    c.stroke();
  }
}
