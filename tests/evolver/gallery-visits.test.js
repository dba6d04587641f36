'use strict';
// evolve's and explore's `visits: false` (the CLI without --out): the same search and the same
// galleries, only without the visit grids that replaying them would add.
const { evolve } = require('../../evolver/evolve');
const { explore } = require('../../evolver/explore');
const { loadGrammar } = require('../../evolver/files-node');

const MAZE = loadGrammar('maze');
const fitness = { kind: 'maze', arenas: ['maze2'], steps: 120 };
const withoutVisits = (entry) => Object.fromEntries(Object.entries(entry).filter(([k]) => k !== 'visits'));

test('evolve: visits false is the same result, its galleries without visit grids', async () => {
  const settings = { runs: 2, generations: 3, population: 20, seed: 4, grammar: MAZE, fitness };
  const full = await evolve(settings);
  const lean = await evolve(settings, { visits: false });
  expect(full.top[0].visits.counts.length).toBe(full.top[0].visits.width * full.top[0].visits.height);
  expect([...lean.top, ...lean.bottom].some((e) => 'visits' in e)).toBe(false);
  expect(lean.top).toEqual(full.top.map(withoutVisits));
  expect(lean.bottom).toEqual(full.bottom.map(withoutVisits));
  expect({ ...lean, top: null, bottom: null, seconds: 0 }).toEqual({ ...full, top: null, bottom: null, seconds: 0 });
});

test('explore: visits false is the same ranking without visit grids', async () => {
  const settings = { grammar: MAZE, samples: 60, seed: 2, top: 5, fitness };
  const full = await explore(settings, { clock: () => 0 });
  const lean = await explore(settings, { clock: () => 0, visits: false });
  expect(full.top[0].visits).toBeDefined();
  expect(lean.top).toEqual(full.top.map(withoutVisits));
  expect(lean.bottom).toEqual(full.bottom.map(withoutVisits));
  expect(lean.evaluations).toBe(full.evaluations);
});
