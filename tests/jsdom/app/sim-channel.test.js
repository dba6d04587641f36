'use strict';
const { createSimChannel } = require('../../../app/renderer/sim-channel');
const { handleSimMessage } = require('../../../app/renderer/sim-service');
const { parse } = require('../../../lang');

const request = { program: parse('ifelse obstacle-ahead? [ right ] [ forward ]'), arena: 'maze1', profile: {}, seed: 0, steps: 40 };

describe('simulator messages', () => {
  test('a run answers with one frame per step and the result without frames', () => {
    const reply = handleSimMessage({ type: 'run', id: 3, ...request });
    expect(reply.type).toBe('done');
    expect(reply.id).toBe(3);
    expect(reply.frames).toHaveLength(reply.result.steps);
    expect(reply.result.frames).toBeUndefined();
    expect(reply.result.path).toHaveLength(reply.result.steps + 1);
  });

  test('bad requests answer with an error message, not an exception', () => {
    expect(handleSimMessage({ type: 'dance', id: 1 })).toEqual({ type: 'error', id: 1, message: "simulator: unknown message type 'dance'" });
    expect(handleSimMessage({ type: 'run', id: 2, ...request, arena: 'nowhere' })).toMatchObject({ type: 'error', message: expect.stringMatching(/unknown arena 'nowhere'/) });
  });

  test('without a worker the channel answers on this thread', async () => {
    const channel = createSimChannel();
    expect(channel.usesWorker).toBe(false);
    const { frames, result } = await channel.run(request);
    expect(frames).toHaveLength(result.steps);
  });

  test('a worker that fails to load hands its waiting runs to this thread', async () => {
    let worker;
    const channel = createSimChannel({
      createWorker: () => {
        worker = { postMessage: jest.fn(), terminate: jest.fn() };
        return worker;
      },
    });
    expect(channel.usesWorker).toBe(true);
    const pending = channel.run(request);
    expect(worker.postMessage).toHaveBeenCalledWith(expect.objectContaining({ type: 'run', id: 1 }));
    worker.onerror({ preventDefault() {} });
    const { result } = await pending;
    expect(result.steps).toBe(40);
    expect(channel.usesWorker).toBe(false);
    expect(worker.terminate).toHaveBeenCalled();
  });

  test('the worker starts with the first run (or start()), not with the page', () => {
    const created = [];
    const channel = createSimChannel({ createWorker: () => { const w = { postMessage: jest.fn(), terminate() {} }; created.push(w); return w; } });
    expect(created).toHaveLength(0);
    channel.start();
    channel.run(request);
    channel.run(request);
    expect(created).toHaveLength(1);
    expect(created[0].postMessage).toHaveBeenCalledTimes(2);
  });

  test('a worker reply resolves the matching run', async () => {
    let worker;
    const channel = createSimChannel({ createWorker: () => (worker = { postMessage: jest.fn(), terminate() {} }) });
    const pending = channel.run(request);
    const sent = worker.postMessage.mock.calls[0][0];
    worker.onmessage({ data: handleSimMessage(sent) });
    await expect(pending).resolves.toMatchObject({ result: { steps: 40 } });
    const failing = channel.run({ ...request, arena: 'nowhere' });
    worker.onmessage({ data: handleSimMessage(worker.postMessage.mock.calls[1][0]) });
    await expect(failing).rejects.toMatchObject({ userFacing: true, message: expect.stringMatching(/unknown arena/) });
  });
});
