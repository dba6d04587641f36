'use strict';
// A real episode from the simulator, drawn: the picture shows its trail where its path went,
// its heatmap where it counted visits, and the robot where the episode ended.
const { loadImage } = require('@napi-rs/canvas');
const lang = require('../../lang');
const { runEpisode } = require('../../sim/episode');
const { getArena } = require('../../sim/arenas');
const { renderPng, layoutFor } = require('../../sim/draw/png-node');
const { makeCanvas, pixelAt, near } = require('./canvas-probe');

async function decode(buffer) {
  const image = await loadImage(buffer);
  const { ctx } = makeCanvas(image.width, image.height);
  ctx.drawImage(image, 0, 0);
  return ctx;
}

test.each(['maze1', 'santa-fe'])('%s: the trail runs through the path the episode reports', async (name) => {
  const arena = getArena(name);
  const program = lang.parse('ifelse obstacle-ahead? [right] [ifelse food-ahead? [forward] [forward left]]');
  const result = runEpisode({ program, arena, steps: 120, seed: 3 });
  const layout = layoutFor(arena, 600, { caption: name, withLegend: true });
  const picture = (show) => decode(renderPng({ arena, result, width: 600, caption: name, show: { robot: false, ...show } }));
  const [withTrail, without] = await Promise.all([picture({}), picture({ trail: false })]);
  const centre = arena.kind === 'grid' ? 0.5 : 0;
  // Midpoints between consecutive poses lie on the line; wrap-around jumps are not drawn.
  const midpoints = [];
  for (let i = 1; i < result.path.length; i += 1) {
    const [a, b] = [result.path[i - 1], result.path[i]];
    const far = Math.abs(a[0] - b[0]) + Math.abs(a[1] - b[1]);
    if (far > 0 && far < arena.width / 2) midpoints.push([(a[0] + b[0]) / 2 + centre, (a[1] + b[1]) / 2 + centre]);
  }
  expect(midpoints.length).toBeGreaterThan(10);
  const at = ([x, y]) => [layout.margin + x * layout.scale, layout.arenaTop + y * layout.scale];
  const shown = midpoints.filter((point) => !near(pixelAt(withTrail, ...at(point)), pixelAt(without, ...at(point)), 30));
  expect(shown.length).toBe(midpoints.length);
});
