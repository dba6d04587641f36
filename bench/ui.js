'use strict';
// `npm run bench:ui`: the app in Debian's Chromium (playwright-core), against `npm run web` as a
// person starts it. Three figures, each next to a baseline measured in the same run:
//  (a) evolve throughput in the browser's evolution worker against the CLI on the same job
//      (Table 5.2 row 1), both as behaviours simulated per second of the search's own clock,
//      taking turns (target ≥ 80 % of the CLI);
//  (b) the arena view's frame rate at 1× speed with trail and heatmap on, while an evolution
//      runs in a worker (target ≥ 55 fps, no frame over 50 ms); baseline: the same replay with
//      nothing else running;
//  (c) page load to a usable workspace (target ≤ 1 s); baseline: a blank page in the same browser.
// Without Chromium it says so and exits 1. Flags: --quick (one round), --json.
const fs = require('fs');
const path = require('path');
const { execFileSync } = require('child_process');
const { startWebHost, launchBrowser, tempProjectsDir, chromiumAvailable, CHROMIUM } = require('../tests/e2e/support/browser'); // the e2e tests' host and browser

const ROOT = path.join(__dirname, '..');
const JOB = { runs: 5, generations: 10, population: 100, seed: 1 };
const GRAMMAR = 'colours-example1';
const FITNESS = { kind: 'codelength', arenas: ['colour'], steps: 300 };
const BACKGROUND_JOB = { runs: 15, generations: 25, population: 250, seed: 2 }; // long enough to outlast a replay

const median = (list) => { const s = [...list].sort((a, b) => a - b); return s[Math.floor(s.length / 2)]; };

/** A page on the app with its workspace usable; resolves with the page and the ms from navigation start. */
async function openApp(browser, url) {
  const page = await browser.newPage({ viewport: { width: 1400, height: 900 } });
  page.setDefaultTimeout(120000);
  await page.goto(url, { timeout: 120000 });
  const loadMs = await page.evaluate(() => new Promise((resolve) => {
    const ready = () => window.evobotStudio && window.evobotStudio.session.state.fileName !== undefined;
    const check = () => (ready() ? resolve(performance.now()) : setTimeout(check, 5));
    check();
  }));
  return { page, loadMs };
}

async function blankPageMs(browser) {
  const page = await browser.newPage();
  await page.goto('data:text/html,<p>blank</p>');
  const ms = await page.evaluate(() => performance.now());
  await page.close();
  return ms;
}

/** Runs one evolve job in a fresh evolution worker of the app (dist/evolve-worker.js) and returns its figures. */
function evolveInWorker(page, settings) {
  return page.evaluate((job) => new Promise((resolve, reject) => {
    const worker = new Worker('dist/evolve-worker.js');
    worker.onmessage = ({ data }) => {
      if (data.type === 'done') { worker.terminate(); resolve({ evaluations: data.result.evaluations, seconds: data.result.seconds }); }
      if (data.type === 'error') { worker.terminate(); reject(new Error(data.message)); }
    };
    worker.postMessage({ type: 'start', job });
  }), { kind: 'evolve', settings, replay: { arenas: settings.fitness.arenas, steps: settings.fitness.steps, seed: 0, fitness: settings.fitness.kind } });
}

/** Starts a long evolve job in a worker of the page and leaves it running (window.__background). */
function startBackgroundEvolution(page, settings) {
  return page.evaluate((job) => {
    const worker = new Worker('dist/evolve-worker.js');
    window.__background = { worker, generations: 0 };
    worker.onmessage = ({ data }) => { if (data.type === 'progress' && data.event.type === 'generation') window.__background.generations += 1; };
    worker.postMessage({ type: 'start', job });
  }, { kind: 'evolve', settings, replay: { arenas: settings.fitness.arenas, steps: settings.fitness.steps, seed: 0, fitness: settings.fitness.kind } });
}

/** The CLI on the same job, a process of its own: its search's evaluations and seconds (--json). */
function evolveInCli() {
  const args = ['evolve', '--grammar', GRAMMAR, '--arena', FITNESS.arenas[0], '--fitness', FITNESS.kind, '--steps', String(FITNESS.steps),
    '--runs', String(JOB.runs), '--generations', String(JOB.generations), '--population', String(JOB.population), '--seed', String(JOB.seed), '--json'];
  const out = JSON.parse(execFileSync(process.execPath, [path.join(ROOT, 'bin', 'evobot.js'), ...args], { encoding: 'utf8' }));
  return { evaluations: out.evaluations, seconds: out.seconds };
}

/** Loads an example, plays it at 1× with trail and heatmap on, and records every frame's interval. */
async function replayFrames(page) {
  await page.getByRole('button', { name: 'Examples' }).click();
  await page.getByRole('dialog').getByRole('button', { name: /listing-5-7\.txt/ }).click();
  for (const id of ['show-trail', 'show-heatmap']) await page.locator(`#${id}`).check();
  await page.locator('#speed-input').fill('3'); // 1×: one episode frame per display frame
  await page.evaluate(() => window.evobotStudio.runControls.settled());
  await page.getByRole('button', { name: 'Reset', exact: true }).click().catch(() => {});
  const record = page.evaluate(() => new Promise((resolve) => {
    const stamps = [];
    const tick = (t) => {
      stamps.push(t);
      if (window.evobotStudio.runControls.player.state === 'finished') resolve(stamps);
      else requestAnimationFrame(tick);
    };
    requestAnimationFrame(tick);
  }));
  await page.getByRole('button', { name: 'Run', exact: true }).click();
  const stamps = await record;
  const intervals = stamps.slice(2).map((t, i) => t - stamps[i + 1]); // from the first frame the replay drew
  const seconds = (stamps[stamps.length - 1] - stamps[1]) / 1000;
  return { frames: intervals.length, fps: intervals.length / seconds, worstMs: Math.max(...intervals), over50: intervals.filter((d) => d > 50).length };
}

async function main() {
  const quick = process.argv.includes('--quick');
  const json = process.argv.includes('--json');
  const log = json ? () => {} : (line) => process.stdout.write(line + '\n');
  if (!chromiumAvailable()) {
    process.stderr.write(`bench:ui: Chromium not found at ${CHROMIUM} (install the chromium package)\n`);
    return 1;
  }
  const rounds = quick ? 1 : 3;
  const projectsDir = tempProjectsDir();
  const host = await startWebHost(projectsDir);
  const browser = await launchBrowser();
  const report = {};
  try {
    // (c) page load
    const loads = [];
    const blanks = [];
    let page = null;
    for (let k = 0; k < rounds; k += 1) {
      blanks.push(await blankPageMs(browser));
      if (page) await page.close();
      ({ page, loadMs: loads[k] } = await openApp(browser, host.url));
    }
    report.pageLoad = { ms: Math.round(median(loads)), baseline: { name: 'blank page', ms: Math.round(median(blanks)) }, targetMs: 1000 };
    report.pageLoad.ratioToBaseline = Number((report.pageLoad.ms / report.pageLoad.baseline.ms).toFixed(1));
    log(`(c) page load to a usable workspace: ${report.pageLoad.ms} ms (median of ${rounds}); a blank page ${report.pageLoad.baseline.ms} ms, so ${report.pageLoad.ratioToBaseline}× (target ≤ 1000 ms)`);

    // (a) evolve throughput, browser worker vs CLI, taking turns
    const grammar = fs.readFileSync(path.join(ROOT, 'grammars', `${GRAMMAR}.bnf`), 'utf8');
    const browserRates = [];
    const cliRates = [];
    let evaluations = 0;
    for (let k = 0; k < rounds; k += 1) {
      const b = await evolveInWorker(page, { ...JOB, grammar, fitness: FITNESS, workers: 0 });
      const c = evolveInCli();
      if (b.evaluations !== c.evaluations) throw new Error(`the browser simulated ${b.evaluations} behaviours, the CLI ${c.evaluations}: not the same job`);
      evaluations = b.evaluations;
      browserRates.push(b.evaluations / b.seconds);
      cliRates.push(c.evaluations / c.seconds);
    }
    const share = median(browserRates) / median(cliRates);
    report.evolveThroughput = {
      job: { ...JOB, grammar: GRAMMAR, fitness: FITNESS }, evaluations, browserPerSecond: Math.round(median(browserRates)),
      baseline: { name: 'evobot evolve (CLI, same job)', perSecond: Math.round(median(cliRates)) }, ratioToBaseline: Number(share.toFixed(2)), target: 0.8,
    };
    log(`(a) evolve in the app's worker, Table 5.2 row 1 (${evaluations} behaviours simulated): ${report.evolveThroughput.browserPerSecond}/s of the search's clock; the CLI on the same job ${report.evolveThroughput.baseline.perSecond}/s; browser = ${Math.round(share * 100)} % of the CLI (target ≥ 80 %)`);

    // (b) frame rate at 1× with trail and heatmap, alone and while an evolution runs in a worker
    const alone = await replayFrames(page);
    await startBackgroundEvolution(page, { ...BACKGROUND_JOB, grammar, fitness: FITNESS, workers: 0 });
    const busy = await replayFrames(page);
    const generationsMeanwhile = await page.evaluate(() => { window.__background.worker.terminate(); return window.__background.generations; });
    report.frameRate = {
      fps: Number(busy.fps.toFixed(1)), worstFrameMs: Math.round(busy.worstMs), framesOver50ms: busy.over50, frames: busy.frames, generationsMeanwhile,
      baseline: { name: 'the same replay, no evolution running', fps: Number(alone.fps.toFixed(1)), worstFrameMs: Math.round(alone.worstMs) },
      ratioToBaseline: Number((busy.fps / alone.fps).toFixed(2)), targetFps: 55, targetWorstMs: 50,
    };
    log(`(b) arena replay at 1×, trail and heatmap on, while an evolution runs in a worker (${generationsMeanwhile} generations meanwhile): ${report.frameRate.fps} fps, worst frame ${report.frameRate.worstFrameMs} ms, ${busy.over50} of ${busy.frames} frames over 50 ms; alone ${report.frameRate.baseline.fps} fps, worst ${report.frameRate.baseline.worstFrameMs} ms (target ≥ 55 fps, no frame over 50 ms)`);
  } finally {
    await browser.close();
    await host.stop();
    fs.rmSync(projectsDir, { recursive: true, force: true });
  }
  if (json) process.stdout.write(JSON.stringify(report) + '\n');
  return 0;
}

main().then((code) => { process.exitCode = code; }, (err) => { process.stderr.write(`bench:ui: ${err.stack || err}\n`); process.exitCode = 1; });
