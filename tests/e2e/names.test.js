'use strict';
// Landmarks and controls a screen reader can tell apart, and panels Esc closes (issue 12, point 9).
const fs = require('fs');
const { describeInBrowser, startWebHost, launchBrowser, tempProjectsDir, openApp } = require('./support/browser');

jest.setTimeout(90000);

let projectsDir;
let host;
let browser;

/** Accessible names that occur more than once among the visible landmarks and controls. */
function repeatedNames() {
  const visible = (el) => el.getClientRects().length > 0 && !el.closest('[hidden]');
  const nameOf = (el) => (el.getAttribute('aria-label') || (el.labels && el.labels[0] && el.labels[0].textContent) || el.textContent).trim().replace(/\s+/g, ' ');
  const seen = new Map();
  const kinds = [['region', '[role="region"], [role="search"], nav, main'], ['control', 'button, select']];
  for (const [kind, selector] of kinds) {
    for (const el of document.querySelectorAll(selector)) {
      if (!visible(el) || el.closest('.blocklyToolboxDiv, .blocklySvg, .injectionDiv')) continue;
      const key = `${kind} "${nameOf(el)}"`;
      seen.set(key, (seen.get(key) || 0) + 1);
    }
  }
  // A region and a control must not share a name either (the "Blocks" region and the "Blocks" select).
  const regions = [...seen.keys()].filter((k) => k.startsWith('region')).map((k) => k.slice(7));
  const clashes = [...seen.keys()].filter((k) => k.startsWith('control') && regions.includes(k.slice(8)));
  return [...[...seen].filter(([, n]) => n > 1).map(([k, n]) => `${k} ×${n}`), ...clashes.map((k) => `${k} is also a region`)];
}

describeInBrowser('names and keys for screen readers', () => {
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

  test('landmarks and controls have unique names, Run stays a plain button, Esc closes the panels and returns focus', async () => {
    const { page, errors } = await openApp(browser, host.url);
    expect(await page.evaluate(repeatedNames)).toEqual([]);
    await page.locator('#btn-connect').click();
    await page.locator('#robot-panel, .robot-panel').first().waitFor();
    expect(await page.evaluate(repeatedNames)).toEqual([]);
    await page.keyboard.press('Escape');
    expect(await page.locator('.robot-panel').isVisible()).toBe(false);
    expect(await page.evaluate(() => document.activeElement.id)).toBe('btn-connect');

    await page.locator('#code-text').fill('forward');
    await page.locator('#code-text').blur();
    await page.locator('#speed-input').fill('0');
    await page.getByRole('button', { name: 'Run', exact: true }).click();
    await page.getByRole('button', { name: 'Pause', exact: true }).waitFor();
    expect(await page.locator('#btn-run').getAttribute('aria-pressed')).toBe(null);
    await page.getByRole('button', { name: 'Stop', exact: true }).click();

    await page.locator('#btn-evolve').click();
    await page.locator('#evolve-panel').waitFor();
    await page.locator('#evolve-panel button').first().focus();
    await page.keyboard.press('Escape');
    expect(await page.locator('#evolve-panel').isVisible()).toBe(false);
    expect(await page.evaluate(() => document.activeElement.id)).toBe('btn-evolve');
    expect(errors).toEqual([]);
    await page.close();
  });
});
