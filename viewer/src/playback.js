// Real-time replay: the run's clock, advanced by the screen's frames at the chosen speed, looping.
export const SPEEDS = [0.1, 0.25, 0.5, 1, 2, 4, 8];

export class Playback {
  constructor(t0, t1) {
    this.t0 = t0;
    this.t1 = t1;
    this.time = t0;
    this.playing = false;
    this.speedIndex = SPEEDS.indexOf(1);
    this.last = null;
  }

  get speed() {
    return SPEEDS[this.speedIndex];
  }

  changeSpeed(step) {
    this.speedIndex = Math.min(SPEEDS.length - 1, Math.max(0, this.speedIndex + step));
  }

  toggle() {
    this.playing = !this.playing && this.t1 > this.t0;
    if (this.playing && this.time >= this.t1) this.time = this.t0;
  }

  seek(t) {
    this.time = Math.min(this.t1, Math.max(this.t0, t));
  }

  // Called once per screen frame with requestAnimationFrame's time stamp (ms).
  tick(now) {
    const dt = this.last === null ? 0 : (now - this.last) / 1000;
    this.last = now;
    if (!this.playing) return;
    this.time += dt * this.speed;
    if (this.time > this.t1) this.time = this.t0 + ((this.time - this.t0) % (this.t1 - this.t0));
  }
}
