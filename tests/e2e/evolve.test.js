'use strict';
// One-click evolve, end to end in Chromium against `npm run web`: a child picks a goal, presses
// Evolve, watches the progress and the chart, stops early, picks a behaviour from the gallery,
// opens it as blocks and runs it, and sees the score the gallery showed.
const fs = require('fs');
const path = require('path');
const lang = require('../../lang');
const { describeInBrowser, startWebHost, launchBrowser, tempProjectsDir, ROOT } = require('./support/browser');

jest.setTimeout(150000);
// Pictures for a person to look at; the docs' own come from `npm run screenshots` (tools/screenshots.js).
const SCREENSHOTS = path.join(ROOT, 'test-artifacts');

let projectsDir;
let host;
let browser;
let page;
const pageErrors = [];
const workerUrls = [];

/** The app under a loaded machine: generous timeouts, errors collected. */
async function openSlowApp(url) {
  const p = await browser.newPage({ viewport: { width: 1400, height: 1000 } });
  p.on('pageerror', (err) => pageErrors.push(err.message));
  p.on('console', (msg) => { if (msg.type() === 'error') pageErrors.push(msg.text()); });
  p.on('worker', (worker) => workerUrls.push(worker.url()));
  p.setDefaultTimeout(60000);
  await p.goto(url, { timeout: 60000 });
  await p.waitForFunction(() => window.evobotStudio && window.evobotStudio.evolvePanel);
  return p;
}

const panelState = () => page.evaluate(() => {
  const { state } = window.evobotStudio.evolvePanel;
  return { generations: state.history.length, running: Boolean(state.running), gallery: state.gallery && state.gallery.top.length };
});

async function setExpert(values) {
  const details = page.locator('#ev-expert');
  if (!(await details.evaluate((d) => d.open))) await details.locator('summary').click();
  for (const [key, value] of Object.entries(values)) await page.locator(`#ev-${key}`).fill(String(value));
}

async function runToEnd() {
  await page.locator('#speed-input').fill('6');
  await page.getByRole('button', { name: 'Run', exact: true }).click();
  await page.waitForFunction(() => window.evobotStudio.runControls.player.state === 'finished');
}

const counter = (name) => page.locator(`#counters [data-counter="${name}"] dd`).textContent();

/**
 * The best gallery card is marked as reaching the goal, and running it in its maze shows what
 * the card said (the beginner level these tests run at: "reached the goal in N steps").
 */
async function expectBestReachesGoal(maze) {
  const best = page.locator('#ev-top .ev-card').first();
  await expect(best.locator('.ev-goal').count()).resolves.toBe(1); // ★: reaches the goal
  const [, steps] = (await best.locator('.ev-score-text').textContent()).match(/^reached the goal in (\d+) steps?$/);
  await best.getByRole('button', { name: 'Open as blocks' }).click();
  expect(await page.evaluate(() => window.evobotStudio.doc.project.arena.name)).toBe(maze);
  await runToEnd();
  await expect(page.locator('#arena-message').getAttribute('class')).resolves.toMatch(/goal/);
  expect(await counter('cSteps')).toBe(steps);
  expect(pageErrors).toEqual([]);
}

describeInBrowser('Evolve panel in a browser', () => {
  beforeAll(async () => {
    projectsDir = tempProjectsDir();
    host = await startWebHost(projectsDir);
    browser = await launchBrowser();
    page = await openSlowApp(host.url);
  });

  afterAll(async () => {
    if (browser) await browser.close();
    if (host) await host.stop();
    fs.rmSync(projectsDir, { recursive: true, force: true });
  });

  test('colour arena, "do something interesting": progress and chart grow, Stop keeps a gallery, a behaviour opens as blocks and runs with the gallery\'s score', async () => {
    await page.getByRole('button', { name: 'Evolve', exact: true }).click();
    await expect(page.locator('#evolve-panel').isVisible()).resolves.toBe(true);
    await page.getByText('Do something interesting').click();
    expect(await page.locator('input[name="ev-arena"]:checked').evaluateAll((boxes) => boxes.map((b) => b.value))).toEqual(['colour']);
    // As many generations as the settings allow: however fast the worker is, Stop comes first.
    await setExpert({ generations: 100000, population: 24, seed: 3 });
    await page.locator('#ev-go').click();

    await page.waitForFunction(() => window.evobotStudio.evolvePanel.state.history.length >= 2);
    const early = { progress: await page.locator('#ev-progress').evaluate((p) => p.value), ...(await panelState()) };
    await page.waitForFunction((n) => window.evobotStudio.evolvePanel.state.history.length >= n + 2, early.generations);
    const later = { progress: await page.locator('#ev-progress').evaluate((p) => p.value), ...(await panelState()) };
    expect(later.progress).toBeGreaterThan(early.progress);
    expect(later.generations).toBeGreaterThan(early.generations);
    expect(later.running).toBe(true);
    expect(await page.evaluate(() => window.evobotStudio.evolvePanel.usesWorker)).toBe(true); // not on the page's thread
    await expect(page.locator('#ev-progress-text').textContent()).resolves.toMatch(/Generation \d+ of run 1 .* s left/);
    fs.mkdirSync(SCREENSHOTS, { recursive: true });
    await page.screenshot({ path: path.join(SCREENSHOTS, 'evolve-running.png') });

    await page.getByRole('button', { name: 'Stop and keep' }).click();
    await page.waitForFunction(() => !window.evobotStudio.evolvePanel.state.running);
    const stopped = await panelState();
    expect(stopped.generations).toBeLessThan(100001); // stopped early
    expect(stopped.gallery).toBeGreaterThan(0);
    await expect(page.locator('#ev-progress-text').textContent()).resolves.toMatch(/^Stopped\./);
    expect(await page.evaluate(() => window.evobotStudio.evolvePanel.state.result.cancelled)).toBe(true);
    await expect(page.locator('#ev-top .ev-card').count()).resolves.toBe(stopped.gallery);
    await expect(page.locator('#ev-bottom .ev-card').count()).resolves.toBeGreaterThan(0);
    await page.locator('.ev-gallery').evaluate((el) => el.scrollIntoView());
    await page.screenshot({ path: path.join(SCREENSHOTS, 'evolve-gallery.png'), fullPage: true });

    // Open the second behaviour as blocks: it replaces the workspace in one undoable step.
    const card = page.locator('#ev-top .ev-card').nth(Math.min(1, stopped.gallery - 1));
    await expect(card.locator('meter.ev-score-bar').count()).resolves.toBe(1); // beginner: "how surprising" as a bar
    const phenotype = await card.locator('canvas').getAttribute('aria-label');
    const before = await page.locator('#code-text').inputValue();
    // The project's own setting before Open (another arena, steps, the title): one Undo brings all of it back.
    await page.locator('#ev-close').click();
    await page.locator('#btn-arena-pick').click();
    await page.getByRole('dialog').getByRole('button', { name: 'Maze I', exact: true }).click();
    await page.locator('#steps-input').fill('777');
    await page.locator('#steps-input').dispatchEvent('change');
    const setting = () => page.evaluate(() => ({
      title: document.getElementById('project-name').textContent, arena: window.evobotStudio.doc.project.arena.name,
      steps: document.getElementById('steps-input').value, projectSteps: window.evobotStudio.doc.project.run.steps,
      arenaTitle: document.getElementById('arena-title').textContent,
    }));
    const mine = await setting();
    expect(mine).toMatchObject({ title: 'Untitled', arena: 'maze1', steps: '777', projectSteps: 777 });
    await page.getByRole('button', { name: 'Evolve', exact: true }).click();
    await card.getByRole('button', { name: 'Open as blocks' }).click();
    await expect(page.locator('#evolve-panel').isVisible()).resolves.toBe(false);
    const codeText = await page.locator('#code-text').inputValue();
    expect(codeText.trim()).toBe(lang.print(lang.parse(phenotype, { source: 'card' })).trim());
    const comment = await page.evaluate(() => window.evobotStudio.editor.workspace.getTopBlocks(true)[0].getCommentText());
    const [, shownScore] = comment.match(/^Found by evolution: Do something interesting, grammar "colours-example2", run 1, generation \d+, how surprising (\d+(?:\.\d)?)\.$/);
    const evolved = await setting();
    expect(evolved).toMatchObject({ arena: 'colour' });
    expect(evolved.title).toMatch(/^Found by evolution/);
    expect(evolved.steps).not.toBe('777');

    // One Undo (the button over the blocks) brings the child's old program back with its title,
    // arena and steps; Redo the evolved one with evolution's.
    await page.locator('#btn-undo').click();
    await page.waitForFunction((old) => document.getElementById('code-text').value === old, before);
    expect(await setting()).toEqual(mine);
    await page.locator('#btn-redo').click();
    await page.waitForFunction((text) => document.getElementById('code-text').value === text, codeText);
    expect(await setting()).toEqual(evolved);

    await runToEnd();
    expect(await counter('cCodelength')).toBe(shownScore);
    expect(pageErrors).toEqual([]);
  });

  test('Maze I, "reach the goal" with the toolbox grammar around locked blocks: evolution fills the empty branch and the program reaches the goal', async () => {
    if (await page.locator('#evolve-panel').isVisible()) await page.getByRole('button', { name: 'Back to my blocks' }).click();
    // The child's program: the thesis's Maze I solution with the first turn taken out.
    const solution = fs.readFileSync(path.join(ROOT, 'examples', 'maze1-solution.txt'), 'utf8');
    const text = page.locator('#code-text');
    await text.fill(solution);
    await text.blur();
    await page.waitForFunction(() => window.evobotStudio.editor.workspace.getAllBlocks(false).length > 30);
    // Lock everything (the program block locks what is inside it), then unlock one turn: its branch is the hole.
    await page.evaluate(() => {
      const { Blockly, editor } = window.evobotStudio;
      const lock = Blockly.ContextMenuRegistry.registry.getItem('evobot_lock_for_evolution');
      const program = editor.workspace.getTopBlocks(true)[0];
      lock.callback({ block: program });
      const firstIfElse = editor.workspace.getAllBlocks(true).find((b) => b.type === 'evobot_ifelse');
      const turn = firstIfElse.getInputTargetBlock('DO');
      lock.callback({ block: turn });
      turn.dispose(true); // the child takes the unlocked turn out: evolution must find one
    });
    await page.getByRole('button', { name: 'Evolve', exact: true }).click();
    await page.getByText('Reach the goal', { exact: true }).click();
    expect(await page.locator('#ev-grammar').inputValue()).toBe('toolbox');
    // Reach the goal starts in Maze II; the child's program is for Maze I.
    expect(await page.locator('input[name="ev-arena"]:checked').evaluateAll((boxes) => boxes.map((b) => b.value))).toEqual(['maze2']);
    await page.locator('input[name="ev-arena"][value="maze1"]').check();
    await page.locator('input[name="ev-arena"][value="maze2"]').uncheck();
    await page.getByText('Keep my locked blocks, evolve the rest').click();
    await setExpert({ generations: 4, population: 12, seed: 0, workers: 2 }); // evaluation in two nested Web Workers
    await page.locator('#ev-go').click();
    await page.waitForFunction(() => window.evobotStudio.evolvePanel.state.gallery && !window.evobotStudio.evolvePanel.state.running, null, { timeout: 120000 });
    await expect(page.locator('#ev-form-error').textContent()).resolves.toBe('');
    expect(workerUrls.filter((url) => url.endsWith('/dist/evolve-eval-worker.js'))).toHaveLength(2);
    await expectBestReachesGoal('maze1');
  });

  test('Maze II, "reach the goal" from scratch with the toolbox grammar: the best program reaches the goal', async () => {
    if (await page.locator('#evolve-panel').isVisible()) await page.getByRole('button', { name: 'Back to my blocks' }).click();
    const text = page.locator('#code-text');
    await text.fill('forward');
    await text.blur();
    await page.waitForFunction(() => document.getElementById('code-status').textContent === 'The blocks and the text agree.');
    await page.getByRole('button', { name: 'Evolve', exact: true }).click();
    await page.getByText('Reach the goal', { exact: true }).click();
    expect(await page.locator('#ev-grammar').inputValue()).toBe('toolbox');
    // The previous test left Maze I chosen: back to the goal's own Maze II.
    await page.locator('input[name="ev-arena"][value="maze2"]').check();
    await page.locator('input[name="ev-arena"][value="maze1"]').uncheck();
    await page.getByLabel('Keep my locked blocks, evolve the rest').uncheck(); // the previous test left it on
    await setExpert({ generations: 10, population: 100, seed: 1, workers: 0 });
    const previousGallery = await page.evaluateHandle(() => window.evobotStudio.evolvePanel.state.gallery);
    await page.locator('#ev-go').click();
    await page.waitForFunction((previous) => {
      const { state } = window.evobotStudio.evolvePanel;
      return state.gallery && state.gallery !== previous && !state.running;
    }, previousGallery, { timeout: 120000 });
    await expect(page.locator('#ev-form-error').textContent()).resolves.toBe('');
    await expectBestReachesGoal('maze2');
  });

  test('Explore: random turn angles of my program, ranked by codelength, with a histogram; watch, compare two, export the gallery', async () => {
    if (await page.locator('#evolve-panel').isVisible()) await page.getByRole('button', { name: 'Back to my blocks' }).click();
    const text = page.locator('#code-text');
    await text.fill('ifelse colour-ahead? red [ left 30 ] [ forward ]\nright 10');
    await text.blur();
    await page.waitForFunction(() => document.getElementById('code-status').textContent === 'The blocks and the text agree.');
    await page.getByRole('button', { name: 'Evolve', exact: true }).click();
    await page.getByText('Do something interesting').click();
    await page.getByRole('tab', { name: 'Explore' }).click();
    await page.locator('#ev-samples').fill('30');
    await page.getByText('Try random turn angles of my program').click();
    await page.getByRole('button', { name: 'Explore!' }).click();
    await page.waitForFunction(() => window.evobotStudio.evolvePanel.state.gallery && !window.evobotStudio.evolvePanel.state.running);
    await expect(page.locator('#ev-histogram').isVisible()).resolves.toBe(true);
    const programs = await page.locator('#ev-top .ev-card canvas').evaluateAll((c) => c.map((x) => x.getAttribute('aria-label')));
    expect(programs.length).toBeGreaterThan(3);
    for (const program of programs) expect(program).toMatch(/^ifelse colour-ahead\? red \[ left \d+ \] \[ forward \]\nright \d+\n?$/);

    await page.locator('#ev-top .ev-card').nth(2).getByRole('button', { name: 'Watch' }).click();
    await page.waitForFunction((text) => document.getElementById('ev-watch-program').textContent === text, programs[2]);
    await page.waitForTimeout(300); // a replay asked for earlier (the best, shown on finishing) must not come back over it
    expect(await page.locator('#ev-watch-program').textContent()).toBe(programs[2]);
    expect(await page.locator('#ev-watch-caption').textContent()).toMatch(/^Watching: how surprising \d/); // the beginner's words

    await page.locator('#ev-top .ev-card').nth(0).getByRole('button', { name: 'Compare' }).click();
    await page.locator('#ev-top .ev-card').nth(1).getByRole('button', { name: 'Compare' }).click();
    await expect(page.locator('#ev-compare figure').count()).resolves.toBe(2);

    const [download] = await Promise.all([page.waitForEvent('download'), page.getByRole('button', { name: 'Save gallery (JSON)' }).click()]);
    const saved = JSON.parse(fs.readFileSync(await download.path(), 'utf8'));
    expect(saved).toMatchObject({ kind: 'explore', goal: 'interesting', arenas: ['colour'] });
    expect(saved.top.map((e) => lang.print(lang.parse(e.phenotype, { source: 'gallery' })))).toEqual(programs);
    expect(pageErrors).toEqual([]);
  });
});
