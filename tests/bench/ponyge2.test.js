'use strict';
// The PonyGE2 row's fitness must eat exactly the food ours counts (else its ratio compares
// different work), and without PonyGE2 the row is skipped with a line saying why. No timing.
const fs = require('fs');
const os = require('os');
const path = require('path');
const { execFileSync, spawnSync } = require('child_process');
const { createFitness } = require('../../evolver/fitness');
const { createRandom } = require('../../evolver/random');
const { mapGenome } = require('../../evolver/mapper');
const { loadGrammar } = require('../../evolver/files-node');
const { getArena } = require('../../sim/arenas');

const RUNNER = path.join(__dirname, '..', '..', 'bench', 'ponyge2', 'run_santa_fe.py');
const hasPython = spawnSync('python3', ['--version']).status === 0;

(hasPython ? test : test.skip)('the PonyGE2 Santa Fe fitness eats what our simulator counts, on 60 random programs (615 steps)', () => {
  const grammar = loadGrammar('santa-fe');
  const random = createRandom(5);
  const programs = [];
  while (programs.length < 60) {
    const { phenotype } = mapGenome(grammar, Array.from({ length: 10 + random.int(80) }, () => random.int(256)), { maxWraps: 10 });
    if (phenotype) programs.push(phenotype);
  }
  const arena = getArena('santa-fe');
  const file = path.join(os.tmpdir(), `ponyge2-check-${process.pid}.json`);
  fs.writeFileSync(file, JSON.stringify({ arena: { width: arena.width, height: arena.height, grid: arena.grid, start: arena.start }, steps: 615, programs }));
  try {
    // --check runs only our fitness module: no PonyGE2 checkout or numpy needed.
    const theirs = JSON.parse(execFileSync('python3', [RUNNER, 'unused', file, '--check'], { encoding: 'utf8' }));
    const evaluate = createFitness({ kind: 'food', arenas: ['santa-fe'], steps: 615 });
    expect(theirs).toEqual(programs.map((p) => evaluate(p).fitness));
    expect(Math.max(...theirs)).toBeGreaterThan(10);
  } finally {
    fs.unlinkSync(file);
  }
});

test('without a PonyGE2 checkout the row is skipped and says why', async () => {
  const lines = [];
  let part;
  const saved = process.env.PONYGE2_DIR;
  process.env.PONYGE2_DIR = path.join(os.tmpdir(), 'no-ponyge2-here');
  try {
    jest.isolateModules(() => { part = require('../../bench/parts/ponyge2'); });
    const report = await part.run({ quick: true, log: (l) => lines.push(l) });
    expect(report.skipped).toMatch(/no PonyGE2 checkout at .*no-ponyge2-here/);
    expect(lines.join('\n')).toMatch(/santa fe vs PonyGE2: skipped, no PonyGE2 checkout .*setup\.sh/);
  } finally {
    if (saved === undefined) delete process.env.PONYGE2_DIR; else process.env.PONYGE2_DIR = saved;
  }
});
