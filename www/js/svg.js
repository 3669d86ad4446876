// A small SVG drawing context with the part of the canvas 2D API the vector plots use
// (js/curves.js: the learning curve and the comparison), so that one drawing function makes
// both the canvas on the page and the SVG export, the same plot in the same units (CSS px).
// Paths are kept in device coordinates (the current transform applied as they are built, as
// a canvas does); text carries its transform.

const ANCHOR = { left: 'start', start: 'start', center: 'middle', right: 'end', end: 'end' };
const BASELINE = { top: 'hanging', hanging: 'hanging', middle: 'central', alphabetic: 'auto', ideographic: 'auto', bottom: 'text-after-edge' };

/** Text for XML. */
function esc(s) {
  return String(s).replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

/** A CSS colour as SVG paint: '#rrggbbaa' → ['#rrggbb', alpha] (SVG 1.1 viewers read no 8-digit hex). */
function paint(c) {
  const m = /^#([0-9a-f]{6})([0-9a-f]{2})$/i.exec(c);
  if (m) return [`#${m[1]}`, parseInt(m[2], 16) / 255];
  const r = /^rgba\(([^,]+),([^,]+),([^,]+),([^)]+)\)$/.exec(String(c).replace(/\s/g, ''));
  if (r) return [`rgb(${r[1]},${r[2]},${r[3]})`, Number(r[4])];
  return [c, 1];
}

const r2 = (v) => Math.round(v * 100) / 100;

export class SvgContext {
  /** @param {number} w @param {number} h  CSS px */
  constructor(w, h) {
    this.w = w;
    this.h = h;
    this.parts = [];
    this.fillStyle = '#000';
    this.strokeStyle = '#000';
    this.lineWidth = 1;
    this.font = '10px sans-serif';
    this.textAlign = 'start';
    this.textBaseline = 'alphabetic';
    this.lineCap = 'butt';
    this.lineJoin = 'miter';
    this.globalAlpha = 1;
    this.m = [1, 0, 0, 1, 0, 0];
    this.dash = [];
    this.stack = [];
    this.path = '';
    this.measure = document.createElement('canvas').getContext('2d');
  }

  save() {
    this.stack.push({ fillStyle: this.fillStyle, strokeStyle: this.strokeStyle, lineWidth: this.lineWidth, font: this.font, textAlign: this.textAlign, textBaseline: this.textBaseline, m: this.m.slice(), dash: this.dash.slice(), globalAlpha: this.globalAlpha });
  }

  restore() {
    const s = this.stack.pop();
    if (s) Object.assign(this, s);
  }

  setTransform(a, b, c, d, e, f) { this.m = [a, b, c, d, e, f]; }
  transform(a, b, c, d, e, f) {
    const [A, B, C, D, E, F] = this.m;
    this.m = [A * a + C * b, B * a + D * b, A * c + C * d, B * c + D * d, A * e + C * f + E, B * e + D * f + F];
  }
  translate(x, y) { this.transform(1, 0, 0, 1, x, y); }
  rotate(t) { this.transform(Math.cos(t), Math.sin(t), -Math.sin(t), Math.cos(t), 0, 0); }
  scale(x, y) { this.transform(x, 0, 0, y, 0, 0); }
  setLineDash(d) { this.dash = d.slice(); }
  getLineDash() { return this.dash.slice(); }
  measureText(text) {
    this.measure.font = this.font;
    return this.measure.measureText(text);
  }

  /** (x, y) through the current transform. */
  p(x, y) {
    const [a, b, c, d, e, f] = this.m;
    return [r2(a * x + c * y + e), r2(b * x + d * y + f)];
  }

  beginPath() { this.path = ''; }
  moveTo(x, y) { this.path += `M${this.p(x, y).join(' ')}`; }
  lineTo(x, y) { this.path += `${this.path ? 'L' : 'M'}${this.p(x, y).join(' ')}`; }
  closePath() { this.path += 'Z'; }
  rect(x, y, w, h) {
    this.moveTo(x, y); this.lineTo(x + w, y); this.lineTo(x + w, y + h); this.lineTo(x, y + h); this.closePath();
  }
  /** Full circles only (the plots' markers); a partial arc is drawn as its chord. */
  arc(x, y, r, a0, a1) {
    const k = Math.hypot(this.m[0], this.m[1]);
    const [cx, cy] = this.p(x, y);
    const rr = r2(r * k);
    if (Math.abs(a1 - a0) >= 2 * Math.PI - 1e-9) {
      this.path += `M${r2(cx - rr)} ${cy}a${rr} ${rr} 0 1 0 ${r2(2 * rr)} 0a${rr} ${rr} 0 1 0 ${r2(-2 * rr)} 0`;
    } else {
      this.lineTo(x + r * Math.cos(a0), y + r * Math.sin(a0));
      this.lineTo(x + r * Math.cos(a1), y + r * Math.sin(a1));
    }
  }

  clip() {}

  fill() {
    if (!this.path) return;
    const [c, a] = paint(this.fillStyle);
    this.parts.push(`<path d="${this.path}" fill="${esc(c)}"${a * this.globalAlpha < 1 ? ` fill-opacity="${r2(a * this.globalAlpha)}"` : ''}/>`);
  }

  stroke() {
    if (!this.path) return;
    const [c, a] = paint(this.strokeStyle);
    const k = Math.hypot(this.m[0], this.m[1]);
    const dash = this.dash.length ? ` stroke-dasharray="${this.dash.map((v) => r2(v * k)).join(' ')}"` : '';
    this.parts.push(`<path d="${this.path}" fill="none" stroke="${esc(c)}" stroke-width="${r2(this.lineWidth * k)}"${a < 1 ? ` stroke-opacity="${r2(a)}"` : ''}${dash} stroke-linejoin="${this.lineJoin}" stroke-linecap="${this.lineCap}"/>`);
  }

  fillRect(x, y, w, h) {
    const saved = this.path;
    this.beginPath(); this.rect(x, y, w, h); this.fill();
    this.path = saved;
  }

  strokeRect(x, y, w, h) {
    const saved = this.path;
    this.beginPath(); this.rect(x, y, w, h); this.stroke();
    this.path = saved;
  }

  text(text, x, y, paintAttrs) {
    const [a, b, c, d, e, f] = this.m.map(r2);
    const transform = a === 1 && b === 0 && c === 0 && d === 1 && e === 0 && f === 0 ? '' : ` transform="matrix(${a} ${b} ${c} ${d} ${e} ${f})"`;
    this.parts.push(`<text x="${r2(x)}" y="${r2(y)}"${transform} style="font: ${esc(this.font)}" text-anchor="${ANCHOR[this.textAlign] || 'start'}" dominant-baseline="${BASELINE[this.textBaseline] || 'auto'}" ${paintAttrs}>${esc(text)}</text>`);
  }

  fillText(text, x, y) {
    const [c, a] = paint(this.fillStyle);
    this.text(text, x, y, `fill="${esc(c)}"${a < 1 ? ` fill-opacity="${r2(a)}"` : ''}`);
  }

  strokeText(text, x, y) {
    const [c] = paint(this.strokeStyle);
    this.text(text, x, y, `fill="none" stroke="${esc(c)}" stroke-width="${r2(this.lineWidth)}"`);
  }

  /** The SVG document; `title` for screen readers and file browsers. */
  toString(title = '') {
    return `<?xml version="1.0" encoding="UTF-8"?>\n<svg xmlns="http://www.w3.org/2000/svg" width="${this.w}" height="${this.h}" viewBox="0 0 ${this.w} ${this.h}">\n`
      + (title ? `<title>${esc(title)}</title>\n` : '')
      + `${this.parts.join('\n')}\n</svg>\n`;
  }
}
