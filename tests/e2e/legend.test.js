'use strict';
// The heatmap legend (issue 12, points 6 and 7): under the arena, never over its start or goal,
// in the saved picture too, and in the UI language.
const fs = require('fs');
const { describeInBrowser, startWebHost, launchBrowser, tempProjectsDir, openApp } = require('./support/browser');

jest.setTimeout(90000);

let projectsDir;
let host;
let browser;

/** Picks a built-in arena by its tile. */
async function pickArena(page, title) {
  await page.locator('#btn-arena-pick').click();
  await page.getByRole('dialog').getByRole('button', { name: title, exact: true }).click();
}

describeInBrowser('the heatmap legend', () => {
  beforeAll(async () => {
    projectsDir = tempProjectsDir();
    host = await startWebHost(projectsDir);
    browser = await launchBrowser();
  });

  afterAll(async () => {
    if (browser) await browser.close();
    if (host) await host.stop();
    fs.rmSync(projectsDir, { recursive: true, force: true });
  });

  test('sits under the arena in Maze III, Hampton Court and Chevening, in the picture too, in the UI language', async () => {
    const { page, errors } = await openApp(browser, host.url);
    // What the legend strip writes (its words are drawn, so they are read where they are drawn).
    await page.evaluate(() => {
      window.legendTexts = [];
      window.arenaTexts = [];
      const fillText = CanvasRenderingContext2D.prototype.fillText;
      CanvasRenderingContext2D.prototype.fillText = function record(text, ...rest) {
        if (this.canvas.id === 'arena-legend') window.legendTexts.push(String(text));
        if (this.canvas.id === 'arena-canvas') window.arenaTexts.push(String(text));
        return fillText.call(this, text, ...rest);
      };
    });
    await page.locator('#code-text').fill('ifelse obstacle-ahead? [ left ] [ forward ]');
    await page.locator('#code-text').blur();
    for (const title of ['Maze III', 'Hampton Court maze', 'Chevening House maze']) {
      await pickArena(page, title);
      await page.locator('#speed-input').fill('6');
      await page.getByRole('button', { name: 'Run', exact: true }).click();
      await page.waitForFunction(() => window.evobotStudio.runControls.player.state === 'finished');
      const arenaBox = await page.locator('#arena-canvas').boundingBox();
      const legendBox = await page.locator('#arena-legend').boundingBox();
      expect({ title, below: legendBox.y >= arenaBox.y + arenaBox.height - 1 }).toEqual({ title, below: true });
      // Switched off, the strip goes and the arena takes its room.
      await page.locator('#show-legend').click();
      expect(await page.locator('#arena-legend').isVisible()).toBe(false);
      await page.locator('#show-legend').click();
      expect(await page.locator('#arena-legend').isVisible()).toBe(true);
    }
    // The saved picture is the arena with the legend strip under it.
    const sizes = await page.evaluate(() => ['arena-canvas', 'arena-legend'].map((id) => document.getElementById(id).height));
    const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Save picture' }).click()]);
    const png = fs.readFileSync(await download.path());
    const picture = { width: png.readUInt32BE(16), height: png.readUInt32BE(20) }; // the IHDR chunk
    expect(picture.height).toBe(sizes[0] + sizes[1]);
    expect(await page.evaluate(() => window.legendTexts)).toContain('Visits per cell (log scale)');
    // The arena itself never got the legend's words: the legend is not drawn over it.
    expect(await page.evaluate(() => window.arenaTexts.filter((text) => /Visits|none/.test(text)))).toEqual([]);
    await page.locator('#language-select').selectOption('de');
    expect(await page.evaluate(() => window.legendTexts.slice(-12))).toContain('Besuche pro Feld (logarithmisch)');
    expect(errors).toEqual([]);
    await page.close();
  });
});
