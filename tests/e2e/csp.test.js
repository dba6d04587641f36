'use strict';
// Issue 15, point 12: the renderer works under the strict CSP (app/csp.js: no inline scripts or
// styles, frame-ancestors 'none') that the web host and Electron send: no violation while the
// app starts, opens its panels and runs, and Blockly's CSS (arriving as blob: style sheets)
// applies. The page refuses to be framed.
const { describeInBrowser, startWebHost, launchBrowser, tempProjectsDir, openApp } = require('./support/browser');
const { CSP } = require('../../app/csp');

let host;
let browser;

describeInBrowser('the renderer under its content security policy', () => {
  beforeAll(async () => {
    host = await startWebHost(tempProjectsDir());
    browser = await launchBrowser();
  }, 120000);
  afterAll(async () => {
    if (browser) await browser.close();
    if (host) await host.stop();
  });

  test('no violation: start, blocks, robot and evolve panels, a run; Blockly styled', async () => {
    const context = await browser.newContext();
    await context.addInitScript(() => {
      window.__cspViolations = [];
      document.addEventListener('securitypolicyviolation', (e) => window.__cspViolations.push(`${e.violatedDirective} ${e.blockedURI} ${e.sourceFile}:${e.lineNumber}`));
    });
    const { page, errors } = await openApp(context, host.url);
    const response = await page.goto(host.url);
    expect(response.headers()['content-security-policy']).toBe(CSP);
    await page.waitForFunction(() => window.evobotStudio && window.evobotStudio.session.state.fileName !== undefined);
    await page.getByRole('button', { name: 'Connect a robot', exact: true }).click();
    await page.getByRole('button', { name: 'Run', exact: true }).click();
    await page.getByRole('button', { name: 'Evolve', exact: true }).click();
    await page.waitForSelector('#evolve-panel:not([hidden])');
    const state = await page.evaluate(() => ({
      violations: window.__cspViolations,
      inlineStyles: document.querySelectorAll('style').length,
      blocklyStyled: getComputedStyle(document.querySelector('.blocklySvg')).display === 'block',
    }));
    expect(state).toEqual({ violations: [], inlineStyles: 0, blocklyStyled: true });
    expect(errors.filter((e) => /Content Security Policy/.test(e))).toEqual([]);
    await context.close();
  }, 120000);

  test('a page of another origin cannot frame the app', async () => {
    const page = await browser.newPage();
    const blocked = [];
    page.on('console', (m) => { if (/frame-ancestors|Refused to frame/.test(m.text())) blocked.push(m.text()); });
    await page.setContent(`<iframe src="${host.url}"></iframe>`);
    await page.waitForTimeout(1500); // no event tells that a frame was refused; the console does, soon after
    const framed = page.frames().find((f) => f.url().startsWith(host.url.split('?')[0]));
    const loaded = framed ? await framed.evaluate(() => Boolean(window.evobotStudio)).catch(() => false) : false;
    expect(loaded).toBe(false);
    await page.close();
  }, 60000);
});
