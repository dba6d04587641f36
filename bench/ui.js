'use strict';
// `npm run bench:ui`: the app in Debian's Chromium (playwright-core), against `npm run web` as a
// person starts it. Three figures, each next to a baseline measured in the same run:
//  (a) evolve throughput in the browser's evolution worker against the CLI on the same job
//      (Table 5.2 row 1, and row 5 as a longer job where a cold JIT weighs less), both as
//      behaviours simulated per second of the search's own clock (evolve()'s seconds: the
//      generations, not the worker's or the process's start-up), taking turns (target ≥ 80 % of
//      the CLI); beside it each whole job's wall clock, start-up included;
//  (b) the arena view's frame rate at 1× speed with trail and heatmap on, while an evolution
//      runs in a worker (target ≥ 55 fps, no frame over 50 ms); baseline: the same replay with
//      nothing else running;
//  (c) page load to a usable workspace (target ≤ 1 s); baseline: a blank page in the same browser.
// Without Chromium it says so and exits 1. Flags: --quick (one round), --json.
const fs = require('fs');
const path = require('path');
const { timeProcess } = require('./measure');
const { parseOptions, UsageError } = require('../cli/args');
const { startWebHost, launchBrowser, tempProjectsDir, chromiumAvailable, CHROMIUM } = require('../tests/e2e/support/browser'); // the e2e tests' host and browser

const ROOT = path.join(__dirname, '..');
const JOBS = [
  { name: 'Table 5.2 row 1', runs: 5, generations: 10, population: 100, seed: 1 },
  { name: 'Table 5.2 row 5', runs: 15, generations: 25, population: 250, seed: 1 },
];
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

/**
 * Gives the page window.__watchBest(worker, best): answers a worker's live best as the evolve panel
 * does, `shown` once its replay would have played to the end at the panel's speed (20 episode
 * frames a display frame, replay-view.js), so the worker sends as many bests as the app's would.
 */
function installWatchBest(page) {
  return page.evaluate(() => {
    window.__watchBest = (worker, best) => {
      let left = Math.ceil((best.episode.frames || []).length / 20) + 1;
      const tick = () => (--left > 0 ? requestAnimationFrame(tick) : worker.postMessage({ type: 'shown' }));
      requestAnimationFrame(tick);
    };
  });
}

/** Runs one evolve job in a fresh evolution worker of the app (dist/evolve-worker.js) and returns its figures. */
function evolveInWorker(page, settings) {
  return page.evaluate((job) => new Promise((resolve, reject) => {
    const started = performance.now();
    const worker = new Worker('dist/evolve-worker.js');
    let bests = 0;
    worker.onmessage = ({ data }) => {
      if (data.type === 'best') {
        bests += 1;
        window.__watchBest(worker, data);
      }
      if (data.type === 'done') {
        worker.terminate();
        resolve({ evaluations: data.result.evaluations, seconds: data.result.seconds, wallSeconds: (performance.now() - started) / 1000, bests });
      }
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
    worker.onmessage = ({ data }) => {
      if (data.type === 'progress' && data.event.type === 'generation') window.__background.generations += 1;
      if (data.type === 'best') window.__watchBest(worker, data);
    };
    worker.postMessage({ type: 'start', job });
  }, { kind: 'evolve', settings, replay: { arenas: settings.fitness.arenas, steps: settings.fitness.steps, seed: 0, fitness: settings.fitness.kind } });
}

/** The CLI on the same job, a process of its own: its search's evaluations and seconds (--json), and the process's wall clock. */
function evolveInCli(job) {
  const args = ['evolve', '--grammar', GRAMMAR, '--arena', FITNESS.arenas[0], '--fitness', FITNESS.kind, '--steps', String(FITNESS.steps),
    '--runs', String(job.runs), '--generations', String(job.generations), '--population', String(job.population), '--seed', String(job.seed), '--json'];
  const done = timeProcess([process.execPath, path.join(ROOT, 'bin', 'evobot.js'), ...args]);
  const out = JSON.parse(done.stdout);
  return { evaluations: out.evaluations, seconds: out.seconds, wallSeconds: done.wall };
}

/** One job in the app's worker and through the CLI, taking turns `rounds` times: the medians. */
async function compareEvolve(page, job, grammar, rounds) {
  const { name, ...ga } = job;
  const browser = { rates: [], walls: [], bests: [] };
  const cli = { rates: [], walls: [] };
  let evaluations = 0;
  for (let k = 0; k < rounds; k += 1) {
    const b = await evolveInWorker(page, { ...ga, grammar, fitness: FITNESS, workers: 0 });
    const c = evolveInCli(ga);
    if (b.evaluations !== c.evaluations) throw new Error(`${name}: the browser simulated ${b.evaluations} behaviours, the CLI ${c.evaluations}: not the same job`);
    evaluations = b.evaluations;
    browser.rates.push(b.evaluations / b.seconds);
    browser.walls.push(b.wallSeconds);
    browser.bests.push(b.bests);
    cli.rates.push(c.evaluations / c.seconds);
    cli.walls.push(c.wallSeconds);
  }
  const share = median(browser.rates) / median(cli.rates);
  return {
    job: name, settings: { ...ga, grammar: GRAMMAR, fitness: FITNESS }, evaluations,
    browserPerSecond: Math.round(median(browser.rates)), browserWallSeconds: Number(median(browser.walls).toFixed(2)), liveBestReplays: median(browser.bests),
    baseline: { name: 'evobot evolve (CLI, same job)', perSecond: Math.round(median(cli.rates)), wallSeconds: Number(median(cli.walls).toFixed(2)) },
    ratioToBaseline: Number(share.toFixed(2)), target: 0.8,
  };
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

// Read by the CLI's own parser, so a mistyped or unknown flag (say --only) is refused, not ignored.
const OPTIONS = {
  quick: { type: 'boolean', default: false },
  json: { type: 'boolean', default: false },
};

async function main() {
  let options;
  try {
    options = parseOptions(process.argv.slice(2), OPTIONS);
  } catch (err) {
    if (!(err instanceof UsageError)) throw err;
    process.stderr.write(`bench:ui: ${err.message} (flags: --quick, --json)\n`);
    return 2;
  }
  const { quick, json } = options;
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
    await installWatchBest(page);
    const grammar = fs.readFileSync(path.join(ROOT, 'grammars', `${GRAMMAR}.bnf`), 'utf8');
    report.evolveThroughput = [];
    for (const job of JOBS) {
      const row = await compareEvolve(page, job, grammar, rounds);
      report.evolveThroughput.push(row);
      log(`(a) evolve in the app's worker, ${row.job} (${row.evaluations} behaviours simulated): ${row.browserPerSecond}/s of the search's clock; the CLI on the same job ${row.baseline.perSecond}/s; browser = ${Math.round(row.ratioToBaseline * 100)} % of the CLI (target ≥ 80 %). Whole job: ${row.browserWallSeconds} s from the worker's start to its gallery (${row.liveBestReplays} live best replays), the CLI's process ${row.baseline.wallSeconds} s`);
    }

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
