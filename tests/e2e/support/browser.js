'use strict';
// End-to-end support: one `npm run web` host (a child process, as a person starts it) and one
// headless Chromium per test file, driven by playwright-core. Without Chromium the suite says
// so loudly, and fails when CI is set.
const fs = require('fs');
const os = require('os');
const path = require('path');
const { spawn } = require('child_process');

const CHROMIUM = process.env.EVOBOT_CHROMIUM || '/usr/bin/chromium';
const ROOT = path.join(__dirname, '..', '..', '..');
const ARTIFACTS = path.join(ROOT, 'test-artifacts');

function chromiumAvailable() {
  return fs.existsSync(CHROMIUM);
}

/** describe() when Chromium is here; otherwise a loud skip, or a failure under CI. */
function describeInBrowser(name, body) {
  if (chromiumAvailable()) return describe(name, body);
  const message = `Chromium not found at ${CHROMIUM}: the end-to-end tests "${name}" did NOT run (install the chromium package).`;
  process.stderr.write(`\n*** ${message} ***\n\n`);
  if (process.env.CI) {
    return describe(name, () => test('needs Chromium', () => { throw new Error(message); }));
  }
  return describe.skip(name, body);
}

/**
 * Starts `node app/web/server.js --port 0` and resolves when it prints its address (with the
 * start's secret token: every test opens `url` as a person opens the printed address).
 * @returns {Promise<{url: string, child: import('child_process').ChildProcess, stop: () => Promise<void>}>}
 */
function startWebHost(projectsDir) {
  return new Promise((resolve, reject) => {
    const child = spawn(process.execPath, [path.join(ROOT, 'app', 'web', 'server.js'), '--port', '0', '--projects', projectsDir], {
      cwd: ROOT, stdio: ['ignore', 'pipe', 'pipe'],
    });
    let output = '';
    const onData = (data) => {
      output += data;
      const match = /Evobot Studio: (http:\/\/127\.0\.0\.1:\d+\/\?token=[\w-]+)/.exec(output);
      if (match) {
        child.stdout.off('data', onData);
        resolve({ url: match[1], child, stop: () => stopChild(child) });
      }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', (d) => { output += d; });
    child.on('exit', (code) => reject(new Error(`npm run web exited (${code}) before it was ready:\n${output}`)));
  });
}

function stopChild(child, signal = 'SIGTERM') {
  return new Promise((resolve) => {
    if (child.exitCode !== null || child.signalCode !== null) return resolve();
    child.once('exit', () => resolve());
    child.kill(signal);
  });
}

// The welcome screen of a first start (docs/lessons.md) is a modal dialog: pages start as if it had
// been seen, unless a test asks for it with newPage({welcome: true}) / newContext({welcome: true}).
function markWelcomed() {
  if (!localStorage.getItem('evobot.lessons')) localStorage.setItem('evobot.lessons', JSON.stringify({ welcomed: true }));
}

async function launchBrowser() {
  const { chromium } = require('playwright-core');
  const browser = await chromium.launch({
    executablePath: CHROMIUM,
    headless: true,
    args: ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--no-first-run'],
  });
  const newContext = browser.newContext.bind(browser); // newPage makes its context through this too
  browser.newContext = async ({ welcome = false, ...options } = {}) => {
    const context = await newContext(options);
    if (!welcome) await context.addInitScript(markWelcomed);
    return context;
  };
  return browser;
}

function tempProjectsDir() {
  return fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-e2e-'));
}

/** A new page on the app, with its console errors collected (a test can assert there are none). */
async function openApp(browser, url, { welcome = false, viewport = { width: 1400, height: 900 } } = {}) {
  const page = await browser.newPage({ viewport, welcome });
  page.setDefaultTimeout(10000);
  const errors = [];
  page.on('pageerror', (err) => errors.push(err.message));
  page.on('console', (msg) => { if (msg.type() === 'error') errors.push(msg.text()); });
  await page.goto(url, { timeout: 30000 }); // a loaded machine can take a while to parse the bundle
  await page.waitForFunction(() => window.evobotStudio && window.evobotStudio.session.state.fileName !== undefined);
  return { page, errors };
}

async function screenshot(page, name) {
  fs.mkdirSync(ARTIFACTS, { recursive: true });
  const file = path.join(ARTIFACTS, `${name}.png`);
  await page.screenshot({ path: file });
  return file;
}

/**
 * Inside a describe: one projects folder, one `npm run web` host and one Chromium for the whole
 * file, started before its tests and stopped after them. The handles are filled in beforeAll.
 * @returns {{projectsDir: string, host: {url: string}, browser: import('playwright-core').Browser}}
 */
function useAppHost() {
  const app = {};
  beforeAll(async () => {
    app.projectsDir = tempProjectsDir();
    app.host = await startWebHost(app.projectsDir);
    app.browser = await launchBrowser();
  });
  afterAll(async () => {
    if (app.browser) await app.browser.close();
    if (app.host) await app.host.stop();
    fs.rmSync(app.projectsDir, { recursive: true, force: true });
  });
  return app;
}

module.exports = { useAppHost, describeInBrowser, chromiumAvailable, CHROMIUM, startWebHost, stopChild, launchBrowser, tempProjectsDir, openApp, screenshot, ROOT };
