'use strict';
// `evobot nxt upload` / `nxt run --on-brick`: the upload's progress is a bar redrawn in place on a
// terminal, and whole lines (no carriage returns) when stderr is piped or a file.
const { progressBar } = require('../../cli/nxt-programs');

function play(stderrIsTTY) {
  let err = '';
  const show = progressBar({ stderrIsTTY, stderr: (s) => { err += s; } }, 'MAZE.rxe');
  for (const sent of [0, 64, 128, 150]) show({ sent, total: 150 });
  return err;
}

test('piped: one whole line once the file is on the brick, no carriage return', () => {
  expect(play(false)).toBe('MAZE.rxe: 150 bytes uploaded\n');
});

test('on a terminal: the bar is redrawn in place and ends its line when full', () => {
  const err = play(true);
  expect(err.split('\r').filter(Boolean)).toHaveLength(4);
  expect(err.endsWith(`MAZE.rxe [${'#'.repeat(30)}] 150/150 bytes\n`)).toBe(true);
});
