'use strict';
const { createEvolveClient } = require('../../../app/renderer/evolve/evolve-client');

describe('the evolve panel\'s end of the evolution worker', () => {
  test('the worker starts with the first job, not with the page, and hears that job\'s messages', () => {
    const created = [];
    const client = createEvolveClient({ createWorker: () => { const w = { postMessage: jest.fn() }; created.push(w); return w; } });
    expect(created).toHaveLength(0);
    const done = jest.fn();
    const job = client.start({ kind: 'evolve' }, { onProgress() {}, onBest() {}, onDone: done, onError() {} });
    expect(created).toHaveLength(1);
    expect(created[0].postMessage).toHaveBeenCalledWith({ type: 'start', job: { kind: 'evolve' } });
    job.stop();
    expect(created[0].postMessage).toHaveBeenLastCalledWith({ type: 'stop' });
    created[0].onmessage({ data: { type: 'done', result: {} } });
    expect(done).toHaveBeenCalledWith({ type: 'done', result: {} });
    expect(client.running).toBe(false);
    expect(created).toHaveLength(1);
  });

  test('where no worker can start, the job runs on this thread and still answers', async () => {
    const client = createEvolveClient({ createWorker: () => null });
    expect(client.usesWorker).toBe(false);
    const error = await new Promise((resolve) => client.start({ kind: 'nonsense' }, { onProgress() {}, onBest() {}, onDone: resolve, onError: resolve }));
    expect(error).toMatchObject({ type: 'error', message: expect.any(String) });
  });
});
