// @ts-check
// The 2-D stroke overlay: the outline being drawn, or the cut line, on a CPU
// canvas above the WebGL one (cheap to composite with a software GL).
//
// The stroke is painted once per frame from the current points (so a stale
// stroke can never stay on screen), incrementally while drawing (only the new
// segments: a small repainted area keeps compositing cheap).

/** @typedef {'outline' | 'line'} StrokeStyle */

export class StrokeOverlay {
  /** @param {HTMLCanvasElement} canvas */
  constructor(canvas) {
    this.canvas = canvas;
    this.ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d', { willReadFrequently: true }));
    /** @type {number[][] | null} the stroke's canvas pixels while one is drawn */
    this.points = null;
    /** @type {StrokeStyle} an outline (drawn as it goes) or a straight line from the press point */
    this.style = 'outline';
    this.drawnUpTo = 0;
    this.queued = false;
    this.inked = false;
    /** device pixels per canvas pixel (sharp strokes on high-density screens) */
    this.ratio = 1;
  }

  /**
   * @param {number} w canvas pixels
   * @param {number} h
   * @param {number} [ratio] device pixels per canvas pixel
   */
  resize(w, h, ratio = 1) {
    this.ratio = ratio;
    this.canvas.width = Math.round(w * ratio);
    this.canvas.height = Math.round(h * ratio);
  }

  /** Points in the current stroke (0 without one). */
  get length() {
    return this.points ? this.points.length : 0;
  }

  /**
   * Start a stroke at a pixel.
   * @param {number[]} px
   * @param {StrokeStyle} style
   */
  start(px, style) {
    this.points = [px];
    this.style = style;
    this.redraw(true);
  }

  /**
   * Add pixels to the stroke.
   * @param {number[][]} pts
   */
  extend(pts) {
    if (!this.points) return;
    for (const p of pts) this.points.push(p);
    this.redraw();
  }

  /**
   * End the stroke; its points stay on screen until the next `redraw(true)`.
   * @returns {number[][] | null}
   */
  finish() {
    const pts = this.points;
    this.points = null;
    return pts;
  }

  /** Drop the stroke and clear the overlay. */
  cancel() {
    this.points = null;
    this.redraw(true);
  }

  // resetting the bitmap (not clearRect, which headless software canvases have been seen to skip)
  clear() {
    if (this.inked) { this.canvas.width = this.canvas.width; this.inked = false; }
    this.drawnUpTo = 0;
  }

  /**
   * Paint at the next frame; `final` clears what is painted first.
   * @param {boolean} [final]
   */
  redraw(final = false) {
    if (final) this.clear();
    if (this.queued) return;
    this.queued = true;
    requestAnimationFrame(() => this.paint());
  }

  paint() {
    this.queued = false;
    const stroke = this.points, ctx = this.ctx;
    if (!stroke) { this.clear(); return; }
    this.inked = true;
    ctx.setTransform(this.ratio, 0, 0, this.ratio, 0, 0); // the bitmap reset by clear() forgets it
    ctx.strokeStyle = this.style === 'line' ? '#ff6b6b' : '#7fd4ff';
    ctx.lineWidth = 2;
    ctx.lineCap = 'round';
    if (this.style === 'line') { // a straight line from the press point
      const a = stroke[0], b = stroke[stroke.length - 1];
      this.canvas.width = this.canvas.width;
      ctx.setTransform(this.ratio, 0, 0, this.ratio, 0, 0);
      ctx.strokeStyle = '#ff6b6b'; ctx.lineWidth = 2; ctx.lineCap = 'round';
      ctx.beginPath(); ctx.moveTo(a[0], a[1]); ctx.lineTo(b[0], b[1]); ctx.stroke();
      return;
    }
    if (stroke.length < 2 || this.drawnUpTo >= stroke.length - 1) return;
    ctx.beginPath();
    ctx.moveTo(stroke[this.drawnUpTo][0], stroke[this.drawnUpTo][1]);
    for (let i = this.drawnUpTo + 1; i < stroke.length; i++) ctx.lineTo(stroke[i][0], stroke[i][1]);
    ctx.stroke();
    this.drawnUpTo = stroke.length - 1;
  }
}
