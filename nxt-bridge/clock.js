'use strict';
// The time the bridge waits by. A link, a robot and an emulated brick take one of these:
// - systemClock: the wall clock (a real brick, the CLI, the app);
// - createVirtualClock(): brick time as the tests want it. Nothing waits in real time: whenever
//   everything is waiting (no promise job left), the clock jumps to the next timer: while a brick
//   is attached, one brick ms at a time when the brick has something to do and in one go over the
//   ms it would only let pass, so a reply due in 3 ms arrives after 3 ms, not after the 1000 ms
//   reply timeout the client armed meanwhile. Pure (no Node built-ins beyond timers).

const { max, min } = Math; // not global lookups: they run every brick ms (docs/nxt.md, "Test speed")

const systemClock = Object.freeze({
  now: () => Date.now(),
  sleep: (ms) => new Promise((resolve) => setTimeout(resolve, ms)),
  setTimeout: (fn, ms) => setTimeout(fn, ms),
  clearTimeout: (id) => clearTimeout(id),
  /** `unref`: the timer does not keep the process alive (a keep-alive, a monitor). */
  setInterval(fn, ms, { unref = false } = {}) {
    const id = setInterval(fn, ms);
    if (unref && id.unref) id.unref();
    return id;
  },
  clearInterval: (id) => clearInterval(id),
  virtual: false,
});

// Runs fn once the promise jobs queued now (and those they queue) have run.
const afterPromiseJobs = typeof setImmediate === 'function' ? (fn) => setImmediate(fn) : (fn) => setTimeout(fn, 0);

function createVirtualClock() {
  let now = 0;
  let nextId = 1;
  const timers = new Map(); // id → {at, fn, every, unref}
  const devices = []; // {tick(): boolean}: advanced one ms at a time; true when the brick sent something
  let scheduled = false;

  function schedule() {
    if (scheduled) return;
    scheduled = true;
    afterPromiseJobs(run);
  }

  function earliest() {
    let best = null;
    for (const [id, t] of timers) if (!best || t.at < best.t.at || (t.at === best.t.at && id < best.id)) best = { id, t };
    return best;
  }

  let refs = 0; // timers that keep the clock going (not unref'd)
  const remove = (id) => {
    const t = timers.get(id);
    if (t && !t.unref) refs -= 1;
    timers.delete(id);
  };

  // One step: fire what is due, else move time on: ms by ms while a brick is attached, until the
  // brick sends something (the client reacts to it before the next step) or a timer is due; with
  // no brick, straight to the next timer.
  function run() {
    scheduled = false;
    if (refs === 0) return; // only keep-alives and monitors left: the test is over
    const next = earliest();
    if (next.t.at <= now) {
      fire(next.id, next.t);
    } else if (devices.length) {
      let sent = false;
      while (!sent && now < next.t.at) {
        // Quiet brick ms (nothing to do but let time pass) are skipped in one go.
        let quiet = next.t.at - now;
        for (const d of devices) quiet = min(quiet, d.quietFor ? d.quietFor() : 0);
        if (quiet >= 1) {
          now += quiet;
          for (const d of devices) d.skip(quiet);
          continue;
        }
        now += 1;
        for (const d of devices) sent = d.tick() || sent;
      }
      for (const d of devices) if (d.flush) d.flush(); // the client may look at the brick's world now
    } else {
      now = next.t.at;
    }
    schedule();
  }

  function fire(id, t) {
    if (t.every) t.at += t.every;
    else remove(id);
    t.fn();
  }

  function add(fn, ms, every, unref) {
    const id = nextId++;
    timers.set(id, { at: now + max(0, ms), fn, every, unref });
    if (!unref) refs += 1;
    schedule();
    return id;
  }

  return {
    now: () => now,
    sleep: (ms) => new Promise((resolve) => add(resolve, ms, 0, false)),
    setTimeout: (fn, ms) => add(fn, ms, 0, false),
    clearTimeout: remove,
    setInterval: (fn, ms, { unref = false } = {}) => add(fn, ms, max(1, ms), unref),
    clearInterval: remove,
    /**
     * Attaches a brick: device.tick() runs one brick ms and says whether the brick sent anything;
     * optionally device.quietFor() says how many coming ms would only pass, and device.skip(ms)
     * passes them at once; device.flush() brings what it works out lazily up to date whenever the
     * clock stops ticking it. Returns a detach function.
     */
    attach(device) {
      devices.push(device);
      schedule();
      return () => {
        const i = devices.indexOf(device);
        if (i >= 0) devices.splice(i, 1);
      };
    },
    /** Wakes the clock after outside input (bytes written to an attached brick). */
    poke: schedule,
    virtual: true,
  };
}

module.exports = { systemClock, createVirtualClock };
