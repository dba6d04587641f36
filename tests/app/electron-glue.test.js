'use strict';
// Issue 15, point 12: the Electron glue, tested without the Electron binary (it cannot run here):
// the app:// protocol's answers, the request filter, and what app/main.js registers, against a
// stand-in for the electron module that records every handler.
const fs = require('fs');
const path = require('path');
const { appResponse, isAllowedRequest, INDEX_URL } = require('../../app/app-protocol');
const { CSP } = require('../../app/csp');
const { RENDERER_DIR } = require('../../app/web/build-renderer');

const ROOT = path.join(__dirname, '..', '..');

describe('the app:// protocol', () => {
  test('serves the renderer page with the CSP header: frame-ancestors none, no inline scripts or styles', () => {
    const index = appResponse(INDEX_URL, RENDERER_DIR);
    expect(index.status).toBe(200);
    expect(index.headers['Content-Type']).toMatch(/^text\/html/);
    expect(index.headers['Content-Security-Policy']).toBe(CSP);
    expect(CSP).toContain("frame-ancestors 'none'");
    expect(CSP).not.toContain('unsafe-inline');
    expect(CSP).not.toContain('unsafe-eval');
    expect(String(index.body)).toContain('<title>Evobot Studio</title>');
  });

  test.each([
    ['app://evobot/../package.json'], ['app://evobot/%2e%2e/%2e%2e/package.json'], ['app://evobot/.hidden'],
    ['app://other/index.html'], ['app://evobot/no-such-file.js'], ['file:///etc/passwd'],
  ])('%s is not found', (url) => {
    expect(appResponse(url, RENDERER_DIR).status).toBe(404);
  });

  test('requests: only the app\'s own files and the blobs and data it made', () => {
    expect(isAllowedRequest('app://evobot/dist/app.js')).toBe(true);
    expect(isAllowedRequest('blob:app://evobot/1234')).toBe(true);
    expect(isAllowedRequest('data:image/png;base64,AA==')).toBe(true);
    for (const url of ['file:///etc/passwd', 'https://example.org/', 'http://127.0.0.1:8080/', 'app://evil/x', 'ws://127.0.0.1/']) expect(isAllowedRequest(url)).toBe(false);
  });
});

describe('app/main.js with a stand-in electron', () => {
  function loadMain() {
    const recorded = { app: {}, contents: {}, session: {}, protocol: {}, windows: [] };
    const fakeContents = () => {
      const on = {};
      return { on: (name, fn) => { on[name] = fn; }, handlers: on, setWindowOpenHandler: (fn) => { on.windowOpen = fn; }, send() {} };
    };
    const electron = {
      app: {
        on: (name, fn) => { recorded.app[name] = fn; },
        whenReady: () => ({ then: () => {} }), // the ready part needs a display: not run here
        getPath: () => '/tmp', getVersion: () => '0',
      },
      protocol: { registerSchemesAsPrivileged: (schemes) => { recorded.protocol.schemes = schemes; }, handle: () => {} },
      BrowserWindow: function BrowserWindow() {}, Menu: {}, ipcMain: { handle() {} }, session: {},
    };
    jest.resetModules();
    jest.doMock('electron', () => electron, { virtual: true });
    jest.isolateModules(() => require('../../app/main'));
    return { recorded, fakeContents };
  }

  test('app:// is registered as a standard, secure scheme before ready', () => {
    const { recorded } = loadMain();
    expect(recorded.protocol.schemes).toEqual([{ scheme: 'app', privileges: { standard: true, secure: true, supportFetchAPI: true } }]);
  });

  test('every web contents refuses navigation and redirects away, new windows and webviews', () => {
    const { recorded, fakeContents } = loadMain();
    const contents = fakeContents();
    recorded.app['web-contents-created']({}, contents);
    const prevented = (name, url) => { let p = false; contents.handlers[name]({ preventDefault: () => { p = true; } }, url); return p; };
    expect(prevented('will-navigate', 'https://example.org/')).toBe(true);
    expect(prevented('will-navigate', 'file:///etc/passwd')).toBe(true);
    expect(prevented('will-redirect', 'https://example.org/')).toBe(true);
    expect(prevented('will-navigate', INDEX_URL)).toBe(false);
    expect(prevented('will-attach-webview')).toBe(true);
    expect(contents.handlers.windowOpen({ url: 'https://example.org/' })).toEqual({ action: 'deny' });
  });

  test('main.js no longer loads file:// and sets the permission check handler', () => {
    const source = fs.readFileSync(path.join(ROOT, 'app', 'main.js'), 'utf8');
    expect(source).not.toMatch(/loadFile|file:/);
    expect(source).toContain('setPermissionCheckHandler(() => false)');
    expect(source).toContain('setPermissionRequestHandler(');
  });
});

test('the packaging config sets the Electron fuses', () => {
  const config = JSON.parse(fs.readFileSync(path.join(ROOT, 'electron-builder.json'), 'utf8'));
  expect(config.electronFuses).toEqual({
    runAsNode: false,
    enableCookieEncryption: true,
    enableNodeOptionsEnvironmentVariable: false,
    enableNodeCliInspectArguments: false,
    enableEmbeddedAsarIntegrityValidation: true,
    onlyLoadAppFromAsar: true,
    loadBrowserProcessSpecificV8Snapshot: false,
    grantFileProtocolExtraPrivileges: false,
  });
  expect(config.asar).toBe(true);
});
