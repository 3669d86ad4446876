// The vowel chart of the panel of model babbling (js/babbling.js) where the environment's scene
// has `vowel_chart` (the core's SceneView: the vocal tract that can close,
// docs/vocal-development.md): the caregiver's vowels (rings, from BabblingLab.scene()) and what
// the agent says for each now (dots at each observed point, BabblingLab.attempts()). Only
// display mapping happens here.
import { fitCanvas } from './canvas.js';

/** The chart's box (Hz): F2 from 2600 down to 600 left to right, F1 from 200 down to 900. */
const VC_F2 = [2600, 600];
const VC_F1 = [200, 900];

/**
 * Draws the chart on `canvas`: `vowels` [{ipa, f1, f2}], `attempts` [{reached_hz: [[F1, F2] |
 * null]}] in the caregiver's order, the attempts in `colour`.
 * @param {HTMLCanvasElement} canvas
 * @param {{ipa: string, f1: number, f2: number}[]} vowels
 * @param {{reached_hz: ([number, number] | null)[]}[]} attempts
 * @param {string} colour
 */
export function drawVowelChart(canvas, vowels, attempts, colour) {
  const { ctx, w, h } = fitCanvas(canvas);
  ctx.fillStyle = '#fff';
  ctx.fillRect(0, 0, w, h);
  const m = 36;
  const X = (f2) => m + ((f2 - VC_F2[0]) / (VC_F2[1] - VC_F2[0])) * (w - 2 * m);
  const Y = (f1) => m / 2 + ((f1 - VC_F1[0]) / (VC_F1[1] - VC_F1[0])) * (h - 1.5 * m);
  ctx.strokeStyle = '#555';
  ctx.strokeRect(m, m / 2, w - 2 * m, h - 1.5 * m);
  ctx.fillStyle = '#333';
  ctx.font = '12px sans-serif';
  ctx.textAlign = 'center';
  ctx.fillText('F2 (Hz)', w / 2, h - 6);
  for (const f2 of [2500, 2000, 1500, 1000]) ctx.fillText(String(f2), X(f2), h - m + 14);
  ctx.textAlign = 'right';
  for (const f1 of [300, 500, 700, 900]) ctx.fillText(String(f1), m - 4, Y(f1) + 4);
  attempts.forEach((a, i) => {
    const v = vowels[i];
    if (!v) return;
    ctx.strokeStyle = colour;
    ctx.fillStyle = colour;
    for (const p of a.reached_hz) {
      if (!p) continue;
      ctx.beginPath();
      ctx.moveTo(X(v.f2), Y(v.f1));
      ctx.lineTo(X(p[1]), Y(p[0]));
      ctx.stroke();
      ctx.beginPath();
      ctx.arc(X(p[1]), Y(p[0]), 3, 0, 2 * Math.PI);
      ctx.fill();
    }
  });
  ctx.textAlign = 'left';
  for (const v of vowels) {
    ctx.strokeStyle = '#111';
    ctx.beginPath();
    ctx.arc(X(v.f2), Y(v.f1), 6, 0, 2 * Math.PI);
    ctx.stroke();
    ctx.fillStyle = '#111';
    ctx.fillText(v.ipa, X(v.f2) + 8, Y(v.f1) - 6);
  }
}
