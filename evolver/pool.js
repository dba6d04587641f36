'use strict';
// Parallel evaluation behind one interface: `createPool({workers, fitness, spawn})` gives
// `{evaluate(jobs) → Promise<results>, close()}`. workers = 0 evaluates on this thread; otherwise
// `spawn()` makes one worker channel {post, onMessage, onError, terminate} — worker_threads in
// Node (pool-node.js), Web Workers in the browser. Jobs are cut into contiguous chunks and the
// results put back in job order, so a search gives the same result for any number of workers.
const { createWorkerCore } = require('./worker-core');

function userError(message, userFacing) {
  const err = new Error(message);
  if (userFacing) err.userFacing = true;
  return err;
}

function createLocalPool(fitness, terminals, loadModule) {
  const handle = createWorkerCore({ loadModule });
  const ready = handle({ type: 'init', fitness, terminals });
  if (ready.type === 'error') throw userError(ready.message, ready.userFacing);
  return {
    size: 0,
    async evaluate(jobs) {
      const reply = handle({ type: 'evaluate', id: 0, jobs });
      if (reply.type === 'error') throw userError(reply.message, reply.userFacing);
      return reply.results;
    },
    async close() {},
  };
}

/** One worker channel with request/reply matching by id. */
function connect(channel) {
  const pending = new Map();
  let nextId = 1;
  const fail = (err) => { for (const { reject } of pending.values()) reject(err); pending.clear(); };
  channel.onMessage((msg) => {
    const waiter = pending.get(msg.id);
    if (!waiter) return;
    pending.delete(msg.id);
    if (msg.type === 'error') waiter.reject(userError(msg.message, msg.userFacing));
    else waiter.resolve(msg);
  });
  channel.onError((err) => fail(err instanceof Error ? err : new Error(String(err))));
  const request = (msg, id) => new Promise((resolve, reject) => {
    pending.set(id, { resolve, reject });
    channel.post(msg);
  });
  return {
    init: (fitness, terminals) => request({ type: 'init', id: 0, fitness, terminals }, 0),
    evaluate: (jobs) => { const id = nextId++; return request({ type: 'evaluate', id, jobs }, id).then((m) => m.results); },
    terminate: () => channel.terminate(),
  };
}

/**
 * @param {{workers?: number, fitness: Object, terminals?: string[], spawn?: function(): Object, loadModule?: function}} options
 *   terminals: the grammar's terminal table, for jobs that carry their derivation's terminals
 */
async function createPool({ workers = 0, fitness, terminals, spawn, loadModule }) {
  if (!workers) return createLocalPool(fitness, terminals, loadModule);
  if (typeof spawn !== 'function') throw new Error('createPool: workers > 0 needs a spawn() for this platform');
  const members = Array.from({ length: workers }, () => connect(spawn()));
  try {
    await Promise.all(members.map((m) => m.init(fitness, terminals)));
  } catch (err) {
    await Promise.all(members.map((m) => m.terminate()));
    throw err;
  }
  return {
    size: workers,
    async evaluate(jobs) {
      const chunk = Math.ceil(jobs.length / members.length);
      const parts = await Promise.all(members.map((m, w) => {
        const slice = jobs.slice(w * chunk, (w + 1) * chunk);
        return slice.length ? m.evaluate(slice) : Promise.resolve([]);
      }));
      return parts.flat();
    },
    async close() { await Promise.all(members.map((m) => m.terminate())); },
  };
}

module.exports = { createPool };
