'use strict';
// Every reader of user input does work linear in its input (issue 15, point 5): each reader is
// timed on an input of size n and of size 4n, and the growth exponent log4(t(4n) / t(n)) is
// reported: about 1 for linear work, 2 for quadratic. The same-run baseline is the reader itself
// at n, so the figure does not depend on the machine's speed or load. The inputs are the
// issue's: words without spaces, "did you mean" over long procedure names, many parameters,
// many `set` lines, a run of '<' in a grammar, a long chain of grammar rules.
const lang = require('../../lang');
const { parseGrammar } = require('../../evolver/grammar');
const { parseArenaText } = require('../../sim/arenas');
const { parseProjectText, newProject } = require('../../app/renderer/project-format');

const LINEAR_ENOUGH = 1.35; // above this a reader is flagged: it grows faster than n log n

const attempt = (fn) => { try { fn(); } catch (err) { if (!err.userFacing) throw err; } };

const READERS = {
  'words without spaces': (n) => () => attempt(() => lang.parse('ROBOT::FORWARD'.repeat(n * 400))),
  'did you mean, long procedure names': (n) => {
    const text = Array.from({ length: n * 10 }, (_, i) => `to p${'x'.repeat(200)}${i}\n forward\nend`).join('\n');
    return () => attempt(() => lang.parse(`${text}\np${'x'.repeat(200)}y`));
  },
  'parameters of one procedure': (n) => {
    const params = Array.from({ length: n * 400 }, (_, i) => `:a${i}`);
    return () => lang.compile(lang.parse(`to f ${params.join(' ')}\nforward\nend\nf ${params.map(() => 1).join(' ')}`));
  },
  'set lines': (n) => {
    const text = Array.from({ length: n * 400 }, (_, i) => `set v${i} ${i}`).join('\n');
    return () => lang.compile(lang.parse(text));
  },
  "a run of '<' in a grammar": (n) => () => attempt(() => parseGrammar(`<s> ::= ${'<'.repeat(n * 1000)}`)),
  'a chain of grammar rules': (n) => {
    const text = Array.from({ length: n * 100 }, (_, i) => `<r${i}> ::= <r${i + 1}> x | y <r${i}> | y`).join('\n') + `\n<r${n * 100}> ::= y`;
    return () => parseGrammar(text);
  },
  'arena walls': (n) => {
    const walls = Array.from({ length: Math.min(1000, n * 4) }, (_, i) => ({ shape: 'rect', x: i % 100, y: 5, w: 1, h: 1 }));
    const text = JSON.stringify({ format: 'evobot-arena', version: 1, name: 'b', kind: 'continuous', width: 100, height: 100, cellSize: 5, walls, start: [{ x: 50, y: 50 }] });
    return () => parseArenaText(text);
  },
  'a project with a long program': (n) => {
    const text = JSON.stringify({ ...newProject(), program: { text: 'forward\n'.repeat(n * 1000), workspace: null } });
    return () => parseProjectText(text);
  },
};

function cpuSeconds(since) {
  const used = process.cpuUsage(since);
  return (used.user + used.system) / 1e6;
}

/** CPU seconds of one call, the least of a few (the least is the one the machine disturbed least). */
function timeOnce(fn, repeats) {
  let best = Infinity;
  for (let r = 0; r < repeats; r++) {
    const start = process.cpuUsage();
    fn();
    best = Math.min(best, cpuSeconds(start));
  }
  return best;
}

async function run({ quick, log }) {
  const n = quick ? 25 : 100;
  const repeats = quick ? 2 : 3;
  const readers = {};
  for (const [name, make] of Object.entries(READERS)) {
    const small = make(n);
    const large = make(4 * n);
    small(); // warm up the JIT
    const t1 = timeOnce(small, repeats);
    const t4 = timeOnce(large, repeats);
    const growth = Math.log(t4 / t1) / Math.log(4);
    readers[name] = { seconds: +t1.toFixed(4), secondsAt4x: +t4.toFixed(4), growth: +growth.toFixed(2), linear: growth <= LINEAR_ENOUGH };
    log(`${name.padEnd(36)} ${(t1 * 1000).toFixed(1)} ms → ${(t4 * 1000).toFixed(1)} ms at 4×: growth n^${growth.toFixed(2)}${growth <= LINEAR_ENOUGH ? '' : '  ← faster than linear'}`);
  }
  const baseline = { name: 'the same reader on a quarter of the input', perSecond: null };
  return { baseline, readers, allLinear: Object.values(readers).every((r) => r.linear) };
}

module.exports = { key: 'input-readers', title: 'Input readers grow linearly (issue 15)', run, READERS };
