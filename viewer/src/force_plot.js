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
  // `cursor`: an element laid over the canvas, moved instead of redrawing the plot every frame.
  constructor(canvas, cursor, data, onSeek) {
    this.canvas = canvas;
    this.cursor = cursor;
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
    this.drawCurves();
    cursor.style.height = `${this.height - PAD.top - PAD.bottom}px`;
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
  }

  showCursor(t) {
    // The canvas is anchored to the window's corner: read its place each time (the window may resize).
    this.cursor.style.left = `${this.canvas.offsetLeft + this.x(t) - 1}px`;
    this.cursor.style.top = `${this.canvas.offsetTop + PAD.top}px`;
  }
}
