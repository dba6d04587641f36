'use strict';
// npm run design-worlds:verify [-- --arenas <dir>] [--searches] [--programs N] [--check]
// Measures the mazes (the built-ins, or maze1..3.json in <dir>) against issue 14's targets and
// prints the figures docs/table-4-1.md reports: each solution in its own maze against Table 4.1,
// every solution in every maze, the random-program share and, with --searches, the 12 Table 4.2
// searches and the in-app goal over 10 seeds (about a minute and a half of one core). --check exits 1 if a target is missed
// (`npm run test:slow` runs it with --searches).
const fs = require('fs');
const path = require('path');
const { validateArena } = require('../../sim/arenas/validate');
const { TABLE_4_1, TARGETS, KNOWN_MISSES, turnFloor } = require('./targets');
const { reachTheGoal } = require('./app-goal');
const { MAZES, solutionText, tableRow, randomPrograms, goalShare, crossRuns, thesisSearch, withinFactor, rowErrors } = require('./measure');

function option(args, name, fallback) {
  const i = args.indexOf(`--${name}`);
  return i >= 0 ? args[i + 1] : fallback;
}

function arenasFrom(dir) {
  if (!dir) return Object.fromEntries(MAZES.map((m) => [m, m]));
  return Object.fromEntries(MAZES.map((m) => {
    const file = path.join(dir, `${m}.json`);
    return [m, validateArena(JSON.parse(fs.readFileSync(file, 'utf8')), file)];
  }));
}

const percent = (x) => `${(100 * x).toFixed(1)} %`;

async function main(args) {
  const arenas = arenasFrom(option(args, 'arenas', null));
  const misses = [];
  const miss = (what) => { misses.push(what); return ' ← MISSED'; };
  const cross = crossRuns(arenas);
  console.log('Solutions in their own maze (steps/turns/walls avoided against Table 4.1):');
  for (const m of MAZES) {
    const row = cross[m][m];
    const e = rowErrors(row, m);
    const t = TABLE_4_1[m];
    const turnsPossible = turnFloor(solutionText(m)) * t.steps <= t.turns * (1 + TARGETS.tolerance);
    const off = [e.steps, e.obstacles, ...(turnsPossible ? [e.turns] : [])].some((x) => x > TARGETS.tolerance);
    const note = !row.goalReached || off ? miss(`${m} solution row`) : turnsPossible ? '' : ' (turns: no run of this program can meet 81)';
    console.log(`  ${m}: ${row.goalReached ? 'goal' : 'NO GOAL'} ${row.steps}/${row.turns}/${row.obstacles} (thesis ${t.steps}/${t.turns}/${t.obstacles}; off by ${percent(e.steps)}, ${percent(e.turns)}, ${percent(e.obstacles)})${note}`);
  }
  console.log('Every solution in every maze (steps if it reaches the goal):');
  for (const sol of MAZES) {
    const cells = MAZES.map((m) => `${m} ${cross[sol][m].goalReached ? cross[sol][m].steps : 'fails'}`);
    const crossing = MAZES.filter((m) => m !== sol && cross[sol][m].goalReached);
    console.log(`  ${sol} solution: ${cells.join(', ')}${crossing.length ? miss(`${sol} solution solves ${crossing.join(', ')}`) : ''}`);
  }
  const programs = randomPrograms(Number(option(args, 'programs', '1000')), Number(option(args, 'seed', '7')));
  console.log(`Random listing-4.1 programs reaching the goal within ${TARGETS.steps} steps (${programs.length} distinct):`);
  for (const m of MAZES) {
    const s = goalShare(arenas[m], programs);
    const fastest = s.reachers.length ? Math.min(...s.reachers.map((p) => tableRow(p.compiled, arenas[m]).steps)) : '–';
    const bad = s.share > TARGETS.maxRandomShare || s.share === 0;
    console.log(`  ${m}: ${s.reached} (${percent(s.share)}), the fastest in ${fastest} steps${bad ? miss(`${m} random share`) : ''}`);
  }
  if (args.includes('--searches')) {
    console.log('Table 4.2 searches, one thread (the best program replayed):');
    for (const m of MAZES) {
      for (const seed of TARGETS.searchSeeds) {
        const r = await thesisSearch(m, seed, arenas[m]);
        const short = withinFactor(r.steps, m) ? '' : KNOWN_MISSES[`${m} evolved best within 2×`] ? ' (outside 2×: a known miss)' : miss(`${m} seed ${seed} outside 2×`);
        console.log(`  ${m} seed ${seed}: ${r.goalReached ? 'goal' : miss(`${m} seed ${seed} no goal`)} ${r.steps}/${r.turns}/${r.obstacles}, fitness ${r.fitness}${short}`);
      }
    }
  }
  if (args.includes('--searches')) {
    // The in-app goal must need evolution: generation 0 rarely reaches the goal, the last usually.
    const runs = [];
    for (let seed = 0; seed < 10; seed++) runs.push(await reachTheGoal(seed));
    const first = runs.filter((r) => r.firstGeneration).length;
    const last = runs.filter((r) => r.lastGeneration).length;
    const bad = first > 2 || last < 7;
    console.log(`In-app "Reach the goal" (seeds 0-9): generation 0 reached the goal in ${first}, the last generation in ${last}${bad ? miss('in-app goal') : ''}`);
  }
  console.log(misses.length ? `${misses.length} target(s) missed: ${misses.join('; ')}` : 'every target met but the known misses');
  for (const [what, why] of Object.entries(KNOWN_MISSES)) console.log(`  known miss: ${what} (${why})`);
  if (args.includes('--check') && misses.length) process.exitCode = 1;
}

main(process.argv.slice(2)).catch((err) => { console.error(err); process.exit(1); });
