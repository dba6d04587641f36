'use strict';
// The NXC tab's Save .nxc and Save .rxe (the .rxe compiled by nbc on the host).
const { createNxcView } = require('../../../app/renderer/nxc-view');
const lang = require('../../../lang');

// jsdom's Blob has no text()/arrayBuffer(): read it as a browser of 2015 would.
function read(blob, as) {
  return new Promise((resolve) => {
    const reader = new FileReader();
    reader.onload = () => resolve(as === 'text' ? reader.result : new Uint8Array(reader.result));
    if (as === 'text') reader.readAsText(blob);
    else reader.readAsArrayBuffer(blob);
  });
}

function setup(call) {
  const pre = document.createElement('pre');
  const saved = [];
  const toasts = [];
  const t = (key, values = {}) => `${key}${values.message ? `: ${values.message}` : ''}`;
  const view = createNxcView({
    pre, profile: () => undefined, host: { call: jest.fn(call) }, t,
    save: (blob, fileName) => saved.push({ blob, fileName }),
    setting: () => ({ title: 'My maze run', steps: 120, profile: {} }),
    toast: (message, isError) => toasts.push([message, isError]),
  });
  return { pre, view, saved, toasts };
}

test('Save .nxc saves the NXC shown, Save .rxe what the host compiled, named after the project', async () => {
  const rxe = Uint8Array.from([0x4d, 0x69, 0x6e, 0x64, 0, 255]);
  const s = setup(async (method, params) => {
    expect(method).toBe('nxc.compile');
    expect(params).toEqual({ program: 'forward\n', steps: 120, profile: '{}' });
    return { base64: Buffer.from(rxe).toString('base64'), bytes: rxe.length };
  });
  s.view.show(lang.parse('forward'));
  s.view.saveNxc();
  expect(s.saved[0].fileName).toBe('My_maze_run.nxc');
  expect(await read(s.saved[0].blob, 'text')).toBe(s.pre.textContent);
  await s.view.saveRxe();
  expect(s.saved[1].fileName).toBe('My_maze_run.rxe');
  expect(await read(s.saved[1].blob, 'bytes')).toEqual(rxe);
});

test('without nbc on the host, Save .rxe says how to install it; an unfinished program saves nothing', async () => {
  const s = setup(async () => { throw Object.assign(new Error('nxc.compile: nbc not found'), { code: 'nbc-missing' }); });
  s.view.show(lang.parse('forward'));
  await s.view.saveRxe();
  expect(s.toasts).toEqual([['nxcNeedNbc', true]]);
  s.view.show({ type: 'Program', body: [{ type: 'Call', name: 'nope', args: [] }], procedures: [] });
  s.view.saveNxc();
  expect(s.saved).toEqual([]);
  expect(s.toasts[1]).toEqual(['nxcNothing', true]);
});
