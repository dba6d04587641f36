'use strict';
// The web host's guards, over real sockets: it serves only its renderer folder, only to
// itself (Host header), the host API only to pages it served (Origin), and nothing to anyone
// without this start's secret token (the printed address's query, then a cookie).
const fs = require('fs');
const os = require('os');
const path = require('path');
const http = require('http');
const WebSocket = require('ws');
const { startWebHost } = require('../../app/web/server');
const { CSP } = require('../../app/csp');

let host;
let projectsDir;

beforeAll(async () => {
  projectsDir = fs.mkdtempSync(path.join(os.tmpdir(), 'evobot-web-'));
  host = await startWebHost({ port: 0, projectsDir, build: false });
});
afterAll(async () => {
  await host.close();
  fs.rmSync(projectsDir, { recursive: true, force: true });
});

const withToken = () => ({ Cookie: `evobot-token-${host.port}=${host.token}` });

function get(urlPath, headers = withToken()) {
  return new Promise((resolve, reject) => {
    const req = http.request({ host: '127.0.0.1', port: host.port, path: urlPath, headers }, (res) => {
      let body = '';
      res.on('data', (d) => { body += d; });
      res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body }));
    });
    req.on('error', reject);
    req.end();
  });
}

function connect(origin, headers = withToken()) {
  return new Promise((resolve) => {
    const ws = new WebSocket(`ws://127.0.0.1:${host.port}/host`, { origin, headers });
    ws.on('open', () => resolve({ ws, opened: true }));
    ws.on('unexpected-response', (_req, res) => resolve({ opened: false, status: res.statusCode }));
    ws.on('error', () => resolve({ opened: false }));
  });
}

function call(ws, message) {
  return new Promise((resolve) => {
    ws.once('message', (data) => resolve(JSON.parse(String(data))));
    ws.send(typeof message === 'string' ? message : JSON.stringify(message));
  });
}

describe('web host', () => {
  test('serves the renderer page with its content security policy', async () => {
    const page = await get('/');
    expect(page.status).toBe(200);
    expect(page.headers['content-type']).toMatch(/text\/html/);
    expect(page.body).toMatch(/Content-Security-Policy[\s\S]*script-src 'self'/);
    expect(page.headers['x-frame-options']).toBe('DENY');
    expect(page.headers['content-security-policy']).toBe(CSP);
    expect(CSP).toMatch(/frame-ancestors 'none'/);
    expect(CSP).not.toMatch(/unsafe-inline/);
  });

  test('serves nothing outside the renderer folder', async () => {
    expect((await get('/../package.json')).status).toBe(404);
    expect((await get('/%2e%2e/%2e%2e/package.json')).status).toBe(404);
    expect((await get('/.hidden')).status).toBe(404);
  });

  test('refuses requests addressed to another host name (DNS rebinding)', async () => {
    expect((await get('/', { ...withToken(), Host: 'evil.example:80' })).status).toBe(403);
    expect((await get('/', { ...withToken(), Origin: 'http://evil.example' })).status).toBe(403);
  });

  test('refuses a WebSocket from another origin, or without one', async () => {
    expect(await connect('http://evil.example')).toEqual({ opened: false, status: 403 });
    expect((await connect(undefined)).opened).toBe(false);
  });

  test('the printed address carries a secret: without it (or with another) nothing is served', async () => {
    expect(host.url).toBe(`http://127.0.0.1:${host.port}/?token=${host.token}`);
    expect(host.token).toMatch(/^[\w-]{32}$/);
    const bare = await get('/', {});
    expect(bare.status).toBe(403);
    expect(bare.body).toContain('open the address `npm run web` printed');
    expect((await get('/?token=guessed', {})).status).toBe(403);
    expect((await get('/', { Cookie: `evobot-token-${host.port}=${'x'.repeat(32)}` })).status).toBe(403);
    const own = `http://127.0.0.1:${host.port}`;
    expect(await connect(own, {})).toEqual({ opened: false, status: 403 });
    expect(await connect(own, { Cookie: `evobot-token-${host.port}=wrong` })).toEqual({ opened: false, status: 403 });
  });

  test('the first load with the token sets an HttpOnly, SameSite=Strict cookie the page then uses', async () => {
    const first = await get(`/?token=${host.token}`, {});
    expect(first.status).toBe(200);
    const [cookie] = first.headers['set-cookie'];
    expect(cookie).toBe(`evobot-token-${host.port}=${host.token}; HttpOnly; SameSite=Strict; Path=/`);
    expect((await get('/index.html', { Cookie: cookie.split(';')[0] })).status).toBe(200);
    const { ws, opened } = await connect(`http://127.0.0.1:${host.port}`, { Cookie: cookie.split(';')[0] });
    expect(opened).toBe(true);
    ws.close();
  });

  test('a text limit counts UTF-8 bytes: 8 Mi × é (16 MiB) is refused with a message, the host lives on', async () => {
    const { ws } = await connect(`http://127.0.0.1:${host.port}`);
    const save = (text, id) => call(ws, { id, method: 'projects.write', params: { name: 'big.evobot', text, baseHash: null } });
    const tooBig = await save('é'.repeat(8 * 1024 * 1024), 1);
    expect(tooBig.error).toMatchObject({ code: 'bad-request', message: "projects.write: 'text' must be a text of at most 8 MiB (in UTF-8)" });
    expect((await save('é'.repeat(4 * 1024 * 1024 + 1), 2)).error.message).toContain('at most 8 MiB');
    const fits = await save(`{"x":"${'é'.repeat(4 * 1024 * 1024 - 8)}"}`, 3);
    expect(fits.error === undefined || fits.error.code !== 'bad-request').toBe(true);
    ws.close();
  }, 120000); // tens of MiB through a socket: slow on a loaded machine, never timed

  test('a frame over the payload limit closes only that connection (1009), never the host', async () => {
    const { ws } = await connect(`http://127.0.0.1:${host.port}`);
    const closed = new Promise((resolve) => ws.on('close', (code) => resolve(code)));
    ws.on('error', () => {});
    ws.send(Buffer.alloc(49 * 1024 * 1024 + 128 * 1024, 0x20));
    expect(await closed).toBe(1009);
    const again = await connect(`http://127.0.0.1:${host.port}`);
    expect((await call(again.ws, { id: 1, method: 'app.info', params: {} })).result.shell).toBe('web');
    again.ws.close();
  }, 120000);

  test('answers host calls from its own origin, with clear errors for bad ones', async () => {
    const { ws, opened } = await connect(`http://127.0.0.1:${host.port}`);
    expect(opened).toBe(true);
    const info = await call(ws, { id: 1, method: 'app.info', params: {} });
    expect(info).toEqual({ id: 1, result: { shell: 'web', version: expect.any(String), projectsFolder: projectsDir } });
    const bad = await call(ws, { id: 2, method: 'projects.read', params: { name: '/etc/passwd' } });
    expect(bad.error).toMatchObject({ code: 'bad-request', message: expect.stringContaining("'name' must be a file name") });
    expect((await call(ws, 'not json')).error.message).toBe('host: a message must be JSON');
    expect((await call(ws, { method: 'app.info' })).error.message).toBe('host: a call needs an integer id');
    ws.close();
  });
});
