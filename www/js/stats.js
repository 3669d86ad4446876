// The few statistics the page shows beside its curves, as the study states them
// (docs/curiosity.md, "How claims are tested"): the seed is the unit, a claim is a mean
// with its 95 % t interval over the seeds, and a paired difference is computed seed by
// seed (Δ = e_a − e_b on the same seed). The numbers are the core's (experiment::paired,
// Interval, t975, through the glue's Lab); this module only words them.

import { babbleGlue } from './wasm.js';

/** The core's statistics (the glue's Lab: loaded before any comparison is shown). */
function core() {
  return babbleGlue().Lab;
}

/** The 0.975 quantile of Student's t with `df` degrees of freedom (the core's `experiment::t975`). */
export function t975(df) {
  return core().t975(df);
}

/**
 * The mean of `values` and the half-width of its 95 % t interval (Infinity for one value):
 * the core's `experiment::Interval`.
 * @param {number[]} values
 * @returns {{n: number, mean: number, sd: number, half: number}}
 */
export function meanInterval(values) {
  return core().interval(values);
}

/** The interval from a summary's mean, sd and number of runs (the committed comparisons keep no per-seed values). */
export function summaryInterval(mean, sd, n) {
  return { n, mean, sd, half: n > 1 ? (t975(n - 1) * sd) / Math.sqrt(n) : Infinity };
}

/**
 * The paired difference a − b over the seeds both have (the core's `experiment::paired`).
 * @param {Map<number, number>} a  value by seed
 * @param {Map<number, number>} b
 */
export function pairedDifference(a, b) {
  return core().paired([...a.entries()], [...b.entries()]);
}

/** "1 seed", "3 seeds". */
export function plural(n, word, many = `${word}s`) {
  return `${n} ${n === 1 ? word : many}`;
}

/** The verdict on an interval of a difference: below 0, above 0, or across it. */
export function verdict(r) {
  if (!(r.n >= 2)) return 'one seed: no interval yet';
  if (r.mean + r.half < 0) return 'lower: the interval lies below 0';
  if (r.mean - r.half > 0) return 'higher: the interval lies above 0';
  return `the interval includes 0: with ${plural(r.n, 'seed')} this difference may be noise`;
}

/** "0.0512 ± 0.0043" (± the 95 % half-interval; "± ?" with one seed); `signed`: "+0.0012 ± …". */
export function fmtInterval(r, digits = 4, signed = false) {
  const sign = (v) => (signed && v > 0 ? '+' : '');
  return `${sign(r.mean)}${r.mean.toFixed(digits)} ± ${Number.isFinite(r.half) ? r.half.toFixed(digits) : '?'}`;
}
