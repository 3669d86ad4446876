// The replayed movement of the panel of model babbling (js/babbling.js) where the environment's
// scene has `arm_tools` (the core's SceneView: the tool-use environment, docs/tool-use.md): an
// arm with a gripper, the two sticks it can grasp, the toys, the cat and the dog, and the objects
// nothing moves, at one step of the last movement the agent made, as it saw it; the episode's
// goal as crosses. The layout is BabblingLab.scene()'s (where each value sits in a frame), the
// frames BabblingLab.movement()'s, the colours and groups the core's looks. Only display
// mapping happens here.
import { fitCanvas, tracePath, fillDisc } from './canvas.js';

const MV_ARM = '#ff5c5c';
/** The scene's box in the environment's coordinates: x from −1.5 to 1.5, y from −1.5 to 1.7. */
const MV_BOX = [-1.5, 1.5, -1.5, 1.7];

/** The environment's (x, y) to CSS px on a w × h canvas, the box kept square. */
function mvMapping(w, h) {
  const [x0, x1, y0, y1] = MV_BOX;
  const u = Math.min(w / (x1 - x0), h / (y1 - y0));
  const ox = (w - u * (x1 - x0)) / 2;
  const oy = (h - u * (y1 - y0)) / 2;
  return { at: (x, y) => [ox + (x - x0) * u, oy + (y1 - y) * u], u };
}

/** The hand's path so far in the movement shown, faint. */
function mvDrawHandPath(ctx, d) {
  const { at, f, sc, k, step } = d;
  const points = [];
  for (let t = 0; t <= step; t++) points.push(at(f[t * sc.stride + sc.joints_at + 4], f[t * sc.stride + sc.joints_at + 5]));
  ctx.strokeStyle = 'rgba(86, 180, 233, 0.45)';
  ctx.lineWidth = 1.5 * k;
  tracePath(ctx, points);
  ctx.stroke();
}

/** The objects in a group (nothing moves them): the unreachable toys hollow, the static objects grey squares (paler when no module explores them). */
function mvDrawStill(ctx, d) {
  const { sc, P, k, look } = d;
  for (const x of sc.objects) {
    if (!look.group(x.name)) continue;
    const [px, py] = P(x.at);
    const r = 6 * k;
    if (x.name.startsWith('static')) {
      ctx.fillStyle = x.module ? '#8a8a8a' : '#4a4a4a';
      ctx.fillRect(px - r, py - r, 2 * r, 2 * r);
    } else {
      ctx.strokeStyle = look.colour(x.name.startsWith('magnet') ? 'toy-1' : 'toy-2');
      ctx.globalAlpha = x.module ? 0.9 : 0.4;
      ctx.lineWidth = 2 * k;
      ctx.beginPath();
      ctx.arc(px, py, r, 0, 2 * Math.PI);
      ctx.stroke();
      ctx.globalAlpha = 1;
    }
  }
}

/** The sticks: a segment from handle to end, the handle a disc. */
function mvDrawSticks(ctx, d) {
  const { sc, obj, P, k, look } = d;
  for (const [i, name] of [[0, 'stick-1'], [1, 'stick-2']]) {
    const [hx, hy] = P(sc.handles_at + 2 * i);
    ctx.strokeStyle = look.colour(name);
    ctx.lineWidth = 4 * k;
    ctx.lineCap = 'round';
    tracePath(ctx, [[hx, hy], P(obj[name].at)]);
    ctx.stroke();
    ctx.fillStyle = look.colour(name);
    fillDisc(ctx, hx, hy, 4 * k);
  }
}

/** The reachable toys, the cat and the dog (lettered): discs, paler when no module explores them. */
function mvDrawMovers(ctx, d) {
  const { obj, P, k, look } = d;
  for (const name of ['toy-1', 'toy-2', 'cat', 'dog']) {
    const [px, py] = P(obj[name].at);
    ctx.fillStyle = look.colour(name);
    ctx.globalAlpha = obj[name].module ? 1 : 0.5;
    fillDisc(ctx, px, py, (name.startsWith('toy') ? 7 : 8) * k);
    ctx.globalAlpha = 1;
    if (name === 'cat' || name === 'dog') {
      ctx.fillStyle = '#111';
      ctx.font = `${Math.round(9 * k)}px system-ui, sans-serif`;
      ctx.textAlign = 'center';
      ctx.textBaseline = 'middle';
      ctx.fillText(name === 'cat' ? 'C' : 'D', px, py);
    }
  }
}

/** The arm: the base, three segments, the joints, the gripper (open: fingers apart). */
function mvDrawArm(ctx, d, open) {
  const { at, P, sc, k } = d;
  const [x0, y0] = at(0, 0);
  ctx.fillStyle = '#777';
  ctx.fillRect(x0 - 8 * k, y0, 16 * k, 8 * k);
  const joints = [[x0, y0], P(sc.joints_at), P(sc.joints_at + 2), P(sc.joints_at + 4)];
  ctx.strokeStyle = MV_ARM;
  ctx.lineWidth = 5 * k;
  ctx.lineCap = 'round';
  tracePath(ctx, joints);
  ctx.stroke();
  ctx.fillStyle = '#fff';
  for (const [x, y] of joints.slice(0, 3)) fillDisc(ctx, x, y, 3 * k);
  const [hx, hy] = joints[3];
  const [wx, wy] = joints[2];
  const len = Math.hypot(hx - wx, hy - wy) || 1;
  const [dx, dy] = [(hx - wx) / len, (hy - wy) / len];
  const spread = (open ? 6 : 2) * k;
  ctx.strokeStyle = '#fff';
  ctx.lineWidth = 2.5 * k;
  for (const side of [-1, 1]) {
    const bx = hx - dy * spread * side;
    const by = hy + dx * spread * side;
    tracePath(ctx, [[bx, by], [bx + dx * 8 * k, by + dy * 8 * k]]);
    ctx.stroke();
  }
}

/** The episode's goal: its object's place at each observed point (crosses; the large one, the last). */
function mvDrawGoal(ctx, d, episode) {
  const { at, sc, k, look } = d;
  const e = episode;
  if (!e || e.module === null || !e.goal.length || e.name === 's') return;
  const width = e.goal.length / sc.points;
  const colour = look.colour(e.name);
  for (let p = 0; p < sc.points; p++) {
    const [x, y] = at(e.goal[p * width], e.goal[p * width + 1]);
    const r = (p === sc.points - 1 ? 9 : 5) * k;
    for (const [c, extra] of [['#000', 2 * k], [colour, 0]]) {
      ctx.strokeStyle = c;
      ctx.lineWidth = (p === sc.points - 1 ? 3 : 2) * k + extra;
      ctx.beginPath();
      ctx.moveTo(x - r, y - r); ctx.lineTo(x + r, y + r);
      ctx.moveTo(x - r, y + r); ctx.lineTo(x + r, y - r);
      ctx.stroke();
    }
  }
}

/**
 * Draws step `step` of the movement `frames` (BabblingLab.movement()) on `canvas`, laid out by
 * `sc` (BabblingLab.scene()), with `episode`'s goal; `look` gives each name's colour and group.
 * @param {HTMLCanvasElement} canvas
 * @param {any} sc
 * @param {Float64Array} frames
 * @param {number} step
 * @param {any} episode
 * @param {{colour: (name: string) => string, group: (name: string) => string | null}} look
 */
export function drawMovement(canvas, sc, frames, step, episode, look) {
  const { ctx, w, h } = fitCanvas(canvas);
  const { at, u } = mvMapping(w, h);
  const k = Math.max(1, Math.min(w, h) / 400); // line widths grow with the canvas
  const o = step * sc.stride;
  const P = (i) => at(frames[o + i], frames[o + i + 1]);
  const obj = Object.fromEntries(sc.objects.map((x) => [x.name, x]));
  const d = { at, P, sc, k, obj, f: frames, step, look };
  ctx.fillStyle = '#111';
  ctx.fillRect(0, 0, w, h);
  // The exploration grid's box ([−1.5, 1.5]²), faint.
  const [bx, by] = at(-1.5, 1.5);
  ctx.strokeStyle = '#333';
  ctx.lineWidth = 1;
  ctx.strokeRect(bx, by, 3 * u, 3 * u);
  mvDrawHandPath(ctx, d);
  mvDrawStill(ctx, d);
  mvDrawSticks(ctx, d);
  mvDrawMovers(ctx, d);
  mvDrawGoal(ctx, d, episode);
  mvDrawArm(ctx, d, frames[o + sc.point_at + 2] > 0);
}
