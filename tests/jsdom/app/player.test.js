'use strict';
const { createPlayer, SPEEDS } = require('../../../app/renderer/player');

const episode = (n) => ({ frames: Array.from({ length: n }, (_, i) => ({ step: i + 1 })), result: { steps: n } });

describe('replay player', () => {
  test('starts at the start pose and steps one frame at a time', () => {
    const player = createPlayer();
    player.load(episode(3));
    expect(player.state).toBe('ready');
    expect(player.frame).toBeNull();
    player.step();
    expect(player.index).toBe(0);
    expect(player.state).toBe('paused');
    player.step();
    player.step();
    expect(player.state).toBe('finished');
    player.step();
    expect(player.index).toBe(2);
  });

  test('endings counts each replay that reaches the end, not each redraw of it (a lesson try per Run)', () => {
    const player = createPlayer();
    player.load(episode(3));
    player.setSpeed(SPEEDS.length - 1); // all at once
    player.play();
    player.tick();
    expect([player.state, player.endings]).toEqual(['finished', 1]);
    player.tick();
    player.step();
    expect(player.endings).toBe(1);
    player.play(); // Run again from the end: a new try
    player.tick();
    expect([player.state, player.endings]).toEqual(['finished', 2]);
  });

  test('normal speed shows one frame per tick; slow motion waits several ticks', () => {
    const player = createPlayer();
    player.load(episode(10));
    player.setSpeed(SPEEDS.findIndex((s) => s.id === 'normal'));
    player.play();
    player.tick();
    player.tick();
    expect(player.index).toBe(1);
    player.setSpeed(SPEEDS.findIndex((s) => s.id === 'slow'));
    for (let i = 0; i < 9; i++) player.tick();
    expect(player.index).toBe(1);
    player.tick();
    expect(player.index).toBe(2);
  });

  test('the fastest speed shows the whole episode in one tick', () => {
    const player = createPlayer();
    player.load(episode(300));
    player.setSpeed(SPEEDS.length - 1);
    player.play();
    player.tick();
    expect(player.index).toBe(299);
    expect(player.finished).toBe(true);
  });

  test('pause keeps the place, stop makes the next play start over, reset returns to the start', () => {
    const player = createPlayer();
    player.load(episode(10));
    player.setSpeed(4); // 4 frames per tick
    player.play();
    player.tick();
    player.pause();
    player.tick();
    expect(player.index).toBe(3);
    player.play();
    player.tick();
    expect(player.index).toBe(7);
    player.stop();
    expect(player.state).toBe('stopped');
    player.play();
    expect(player.index).toBe(-1);
    player.tick();
    player.reset();
    expect(player.index).toBe(-1);
    expect(player.state).toBe('ready');
  });

  test('reports every change and ignores ticks while not playing', () => {
    const seen = [];
    const player = createPlayer({ onChange: (p) => seen.push(p.state) });
    player.tick();
    player.load(episode(1));
    player.play();
    player.tick();
    expect(seen).toEqual(['ready', 'playing', 'finished']);
  });
});
