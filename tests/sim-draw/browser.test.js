'use strict';
// The same drawScene in headless Chromium's own canvas: the renderer's picture and the PNG
// export's agree pixel for pixel at the probed points (up to anti-aliasing).
const path = require('path');
const esbuild = require('esbuild');
const { describeInBrowser, launchBrowser } = require('../e2e/support/browser');
const { drawScene } = require('../../sim/draw');
const { makeCanvas, pixelAt, near, testArena, visitsWith } = require('./canvas-probe');

const SCALE = 4;
const scene = {
  arena: testArena(),
  result: {
    visits: visitsWith(10, 5, { '1,2': 3, '2,2': 40, '3,2': 1 }),
    path: [[10, 25, 0], [20, 25, 0], [30, 25, 0], [40, 25, 0]],
  },
  frame: { x: 40, y: 25, heading: 0, distanceCm: 12, colour: { r: 52, g: 93, b: 169, name: 'blue' }, bump: false, step: 3 },
  scale: SCALE,
};
// World points (cm) where the layers show: floor, goal, wall, boundary, heat, trail, robot, ray.
const PROBES = [[35, 10], [84, 34], [52, 10], [0.25, 25], [15, 22], [25, 28], [25, 25], [40, 25], [55, 25]];

describeInBrowser('drawScene in Chromium', () => {
  let browser;
  beforeAll(async () => {
    browser = await launchBrowser();
  }, 30000);
  afterAll(async () => {
    if (browser) await browser.close();
  });

  test('matches the Node canvas at every probe', async () => {
    const bundle = esbuild.buildSync({
      entryPoints: [path.join(__dirname, '..', '..', 'sim', 'draw', 'index.js')],
      bundle: true, write: false, format: 'iife', globalName: 'evobotDraw', platform: 'browser',
    }).outputFiles[0].text;
    const page = await browser.newPage();
    const errors = [];
    page.on('pageerror', (err) => errors.push(err.message));
    await page.setContent('<canvas width="400" height="200"></canvas>');
    await page.addScriptTag({ content: bundle });
    const inBrowser = await page.evaluate(({ options, probes, scale }) => {
      const ctx = document.querySelector('canvas').getContext('2d');
      window.evobotDraw.drawScene(ctx, options);
      return probes.map(([x, y]) => Array.from(ctx.getImageData(Math.floor(x * scale), Math.floor(y * scale), 1, 1).data));
    }, { options: scene, probes: PROBES, scale: SCALE });
    await page.close();

    const { ctx } = makeCanvas(400, 200);
    drawScene(ctx, scene);
    const inNode = PROBES.map(([x, y]) => pixelAt(ctx, x * SCALE, y * SCALE));
    expect(errors).toEqual([]);
    expect(new Set(inNode.map(String)).size).toBeGreaterThanOrEqual(7); // the probes see different layers
    PROBES.forEach((probe, i) => {
      if (!near(inBrowser[i], inNode[i], 6)) throw new Error(`at ${probe}: browser ${inBrowser[i]} vs node ${inNode[i]}`);
    });
  }, 30000);
});
