'use strict';
// The static geometry as line segments in a uniform grid of buckets, for the two queries the
// robot makes every step: an ultrasonic ray and a swept circle (the body driving forward).
// Built once per arena from the matter-js bodies' vertices; queries touch only nearby buckets.

// Not global lookups: every step's queries call them (docs/nxt.md, "Test speed").
const { abs, ceil, floor, hypot, max, min, sqrt, SQRT2 } = Math;
const BUCKET_CM = 20;
const NEAR_CELL_CM = 5; // cells of the near-segment lists that answer short sweeps
const NO_HIT = Infinity;
const BEAM_HALF_WIDTH_CM = 0.5; // the ultrasonic beam's half-width where it meets a wall's end (see rayHit)

function pointSegmentDistance(px, py, ax, ay, bx, by) {
  const ex = bx - ax;
  const ey = by - ay;
  const len2 = ex * ex + ey * ey;
  const t = len2 === 0 ? 0 : max(0, min(1, ((px - ax) * ex + (py - ay) * ey) / len2));
  const dx = px - (ax + t * ex);
  const dy = py - (ay + t * ey);
  return sqrt(dx * dx + dy * dy);
}

/**
 * For each cell, the segments a circle of radius + travel <= reach starting anywhere in the cell
 * could touch: those within reach of the cell centre plus half the cell diagonal.
 */
function nearSegmentLists(segments, minX, minY, cols, rows, reach) {
  const near = Array.from({ length: cols * rows }, () => []);
  const limit = reach + (NEAR_CELL_CM * SQRT2) / 2;
  // Only cells whose centre lies in the segment's bounding box grown by the limit can be near it.
  const firstCell = (lo, origin) => max(0, ceil((lo - origin) / NEAR_CELL_CM - 0.5));
  const lastCell = (hi, origin, count) => min(count - 1, floor((hi - origin) / NEAR_CELL_CM - 0.5));
  segments.forEach((s, i) => {
    const r1 = lastCell(max(s.ay, s.by) + limit, minY, rows);
    const c1 = lastCell(max(s.ax, s.bx) + limit, minX, cols);
    for (let r = firstCell(min(s.ay, s.by) - limit, minY); r <= r1; r += 1) {
      for (let c = firstCell(min(s.ax, s.bx) - limit, minX); c <= c1; c += 1) {
        const cx = minX + (c + 0.5) * NEAR_CELL_CM;
        const cy = minY + (r + 0.5) * NEAR_CELL_CM;
        if (pointSegmentDistance(cx, cy, s.ax, s.ay, s.bx, s.by) <= limit) near[r * cols + c].push(i);
      }
    }
  });
  return near.map((list) => Int32Array.from(list));
}

/**
 * @param {{ax, ay, bx, by, visible}[]} segments  visible = seen by the ultrasonic sensor
 * @param {{minX, minY, maxX, maxY}} bounds        the area the robot can be in (cm)
 * @param {number} sweepReach  radius + travel of the common short sweep (one step), answered from
 *   per-cell lists of nearby segments; longer sweeps walk the buckets
 */
function createSegmentGrid(segments, bounds, sweepReach = 0) {
  const minX = bounds.minX - BUCKET_CM;
  const minY = bounds.minY - BUCKET_CM;
  const cols = max(1, ceil((bounds.maxX - minX + BUCKET_CM) / BUCKET_CM));
  const rows = max(1, ceil((bounds.maxY - minY + BUCKET_CM) / BUCKET_CM));
  const count = segments.length;
  const ax = new Float64Array(count);
  const ay = new Float64Array(count);
  const bx = new Float64Array(count);
  const by = new Float64Array(count);
  const visible = new Uint8Array(count);
  const beamMargin = new Float64Array(count); // BEAM_HALF_WIDTH_CM as a fraction of the segment's length
  // What every sweep recomputed per segment, computed once by the same expressions (same floats):
  // the side vector, its length and squared length, and the unit normal.
  const sideX = new Float64Array(count);
  const sideY = new Float64Array(count);
  const sideLength = new Float64Array(count);
  const sideLength2 = new Float64Array(count);
  const normalX = new Float64Array(count);
  const normalY = new Float64Array(count);
  const buckets = Array.from({ length: cols * rows }, () => []);
  const colOf = (x) => min(cols - 1, max(0, floor((x - minX) / BUCKET_CM)));
  const rowOf = (y) => min(rows - 1, max(0, floor((y - minY) / BUCKET_CM)));

  segments.forEach((s, i) => {
    ax[i] = s.ax; ay[i] = s.ay; bx[i] = s.bx; by[i] = s.by; visible[i] = s.visible ? 1 : 0;
    const length = hypot(s.bx - s.ax, s.by - s.ay);
    beamMargin[i] = length > 0 ? BEAM_HALF_WIDTH_CM / length : 0;
    const sx = s.bx - s.ax;
    const sy = s.by - s.ay;
    const len = sqrt(sx * sx + sy * sy);
    sideX[i] = sx;
    sideY[i] = sy;
    sideLength[i] = len;
    sideLength2[i] = len * len;
    normalX[i] = len === 0 ? 0 : -sy / len;
    normalY[i] = len === 0 ? 0 : sx / len;
    // A segment goes into every bucket its bounding box (grown by the beam's margin) touches:
    // conservative, never misses.
    const m = BEAM_HALF_WIDTH_CM;
    for (let r = rowOf(min(s.ay, s.by) - m); r <= rowOf(max(s.ay, s.by) + m); r += 1) {
      for (let c = colOf(min(s.ax, s.bx) - m); c <= colOf(max(s.ax, s.bx) + m); c += 1) buckets[r * cols + c].push(i);
    }
  });
  const bucketLists = buckets.map((list) => Int32Array.from(list));
  const nearCols = ceil((cols * BUCKET_CM) / NEAR_CELL_CM);
  const nearRows = ceil((rows * BUCKET_CM) / NEAR_CELL_CM);
  const nearLists = nearSegmentLists(segments, minX, minY, nearCols, nearRows, sweepReach);
  // nothingNear asks this every step: one byte per cell, not a load of each cell's list.
  const nearNone = Uint8Array.from(nearLists, (list) => (list.length === 0 ? 1 : 0));
  // Stamps dedupe segments met in several buckets within one query.
  const stamp = new Uint32Array(count);
  let query = 0;

  /**
   * Distance along the unit ray (dx, dy) from (px, py) to the nearest visible segment, or Infinity.
   * The segment counts BEAM_HALF_WIDTH_CM longer at each end: the sensor's beam has a width, so a
   * ray running exactly along a wall's end still echoes (an ideal line would flip between hit and
   * miss on a sub-millimetre pose difference).
   */
  function rayHit(px, py, i, dx, dy) {
    const ex = bx[i] - ax[i];
    const ey = by[i] - ay[i];
    const denom = dx * ey - dy * ex;
    if (denom === 0) return NO_HIT;
    const wx = ax[i] - px;
    const wy = ay[i] - py;
    const t = (wx * ey - wy * ex) / denom;
    const u = (wx * dy - wy * dx) / denom;
    const margin = beamMargin[i];
    return t >= 0 && u >= -margin && u <= 1 + margin ? t : NO_HIT;
  }

  /**
   * Casts a ray and returns the distance to the first visible segment within maxDist (or Infinity).
   * Walks the buckets along the ray (Amanatides–Woo), so the cost grows with the distance travelled.
   */
  function castRay(px, py, dx, dy, maxDist) {
    query += 1;
    let c = colOf(px);
    let r = rowOf(py);
    const stepC = dx > 0 ? 1 : -1;
    const stepR = dy > 0 ? 1 : -1;
    const nextX = minX + (dx > 0 ? c + 1 : c) * BUCKET_CM;
    const nextY = minY + (dy > 0 ? r + 1 : r) * BUCKET_CM;
    let tMaxX = dx !== 0 ? (nextX - px) / dx : NO_HIT;
    let tMaxY = dy !== 0 ? (nextY - py) / dy : NO_HIT;
    const tDeltaX = dx !== 0 ? BUCKET_CM / abs(dx) : NO_HIT;
    const tDeltaY = dy !== 0 ? BUCKET_CM / abs(dy) : NO_HIT;
    let best = NO_HIT;
    for (;;) {
      const list = bucketLists[r * cols + c];
      for (let k = 0; k < list.length; k += 1) {
        const i = list[k];
        if (stamp[i] === query || !visible[i]) continue;
        stamp[i] = query;
        const t = rayHit(px, py, i, dx, dy);
        if (t < best) best = t;
      }
      const exit = min(tMaxX, tMaxY);
      // A hit inside the bucket just searched is final; so is leaving the range or the grid.
      if (best <= exit || exit > maxDist) break;
      if (tMaxX < tMaxY) { c += stepC; tMaxX += tDeltaX; } else { r += stepR; tMaxY += tDeltaY; }
      if (c < 0 || c >= cols || r < 0 || r >= rows) break;
    }
    return best <= maxDist ? best : NO_HIT;
  }

  /** Smallest t >= 0 at which a circle of radius rad centred at p + t·d touches the point (qx, qy). */
  function sweepPoint(px, py, dx, dy, rad, qx, qy) {
    const wx = px - qx;
    const wy = py - qy;
    const b = wx * dx + wy * dy;
    const c = wx * wx + wy * wy - rad * rad;
    if (c <= 0) return b < 0 ? 0 : NO_HIT; // already touching: blocked only when moving closer
    const disc = b * b - c;
    if (disc < 0 || b > 0) return NO_HIT;
    return -b - sqrt(disc);
  }

  /** Smallest t >= 0 at which the swept circle touches segment i (its side or either end). */
  function sweepSegment(px, py, dx, dy, rad, i) {
    let best = min(sweepPoint(px, py, dx, dy, rad, ax[i], ay[i]), sweepPoint(px, py, dx, dy, rad, bx[i], by[i]));
    if (sideLength[i] === 0) return best;
    // Unit normal, oriented towards the circle's centre.
    let nx = normalX[i];
    let ny = normalY[i];
    let dist = (px - ax[i]) * nx + (py - ay[i]) * ny;
    if (dist < 0) { nx = -nx; ny = -ny; dist = -dist; }
    const approach = dx * nx + dy * ny; // < 0 when moving towards the line
    if (approach < 0) {
      const t = dist <= rad ? 0 : (dist - rad) / -approach;
      const cx = px + t * dx;
      const cy = py + t * dy;
      const along = ((cx - ax[i]) * sideX[i] + (cy - ay[i]) * sideY[i]) / sideLength2[i];
      if (along >= 0 && along <= 1 && t < best) best = t;
    }
    return best;
  }

  /** How far a circle of radius rad at p can travel along the unit direction d (up to dist) before touching. */
  function sweepCircle(px, py, dx, dy, rad, dist) {
    const nc = floor((px - minX) / NEAR_CELL_CM);
    const nr = floor((py - minY) / NEAR_CELL_CM);
    if (rad + dist <= sweepReach && nc >= 0 && nr >= 0 && nc < nearCols && nr < nearRows) {
      const near = nearLists[nr * nearCols + nc];
      let nearest = dist;
      for (let k = 0; k < near.length; k += 1) {
        const t = sweepSegment(px, py, dx, dy, rad, near[k]);
        if (t < nearest) nearest = t;
      }
      return nearest;
    }
    query += 1;
    const ex = px + dx * dist;
    const ey = py + dy * dist;
    const c0 = colOf(min(px, ex) - rad);
    const c1 = colOf(max(px, ex) + rad);
    const r0 = rowOf(min(py, ey) - rad);
    const r1 = rowOf(max(py, ey) + rad);
    let best = dist;
    for (let r = r0; r <= r1; r += 1) {
      for (let c = c0; c <= c1; c += 1) {
        const list = bucketLists[r * cols + c];
        for (let k = 0; k < list.length; k += 1) {
          const i = list[k];
          if (stamp[i] === query) continue;
          stamp[i] = query;
          const t = sweepSegment(px, py, dx, dy, rad, i);
          if (t < best) best = t;
        }
      }
    }
    return best;
  }

  /** True when no segment is within reach of any sweep (radius + travel <= sweepReach) from here. */
  function nothingNear(px, py) {
    const nc = floor((px - minX) / NEAR_CELL_CM);
    const nr = floor((py - minY) / NEAR_CELL_CM);
    return nc >= 0 && nr >= 0 && nc < nearCols && nr < nearRows && nearNone[nr * nearCols + nc] === 1;
  }

  return { castRay, sweepCircle, nothingNear, segmentCount: count };
}

module.exports = { createSegmentGrid };
