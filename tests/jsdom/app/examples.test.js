'use strict';
const { arenaForExample, projectFromExample } = require('../../../app/renderer/examples');

const names = ['maze1', 'maze2', 'maze3', 'colour', 'line', 'santa-fe'];

describe('examples menu', () => {
  test('picks the arena a program example was written for', () => {
    expect(arenaForExample({ file: 'maze3-solution.txt', text: 'forward' }, names)).toBe('maze3');
    expect(arenaForExample({ file: 'roamer.txt', text: '; Roamer\n; arena: santa-fe\nforward' }, names)).toBe('santa-fe');
    expect(arenaForExample({ file: 'line-follower.txt', text: 'forward' }, names)).toBe('line');
    expect(arenaForExample({ file: 'listing-5-5.txt', text: 'forward' }, names)).toBe('colour');
  });

  test('a program example becomes a new project with its text', () => {
    const project = projectFromExample({ file: 'maze1-solution.txt', kind: 'program', title: 'Maze I solution', text: 'forward\n' }, names);
    expect(project.title).toBe('Maze1 solution');
    expect(project.arena.name).toBe('maze1');
    expect(project.program).toEqual({ text: 'forward\n', workspace: null });
  });
});
