'use strict';
// The evolve panel's chart and histogram write their axes' numbers in the UI language.
const { drawFitnessChart, drawHistogram } = require('../../../app/renderer/evolve/chart');

/** A 2D context that keeps the text drawn on it. */
function recordingContext() {
  const texts = [];
  const ctx = new Proxy({}, {
    get: (target, name) => (name === 'fillText' ? (text) => texts.push(text) : target[name] ?? (() => {})),
    set: (target, name, value) => { target[name] = value; return true; },
  });
  return { ctx, texts };
}

const HISTORY = [{ best: 20400, mean: 20400 }, { best: 21644.4, mean: 20800 }];

test.each([['en', ['21.6k', '20.4k']], ['de', ['21,6k', '20,4k']], ['fr', ['21,6k', '20,4k']]])('in %s the fitness axis says %j', (language, ticks) => {
  const { ctx, texts } = recordingContext();
  drawFitnessChart(ctx, HISTORY, { width: 300, height: 150, label: 'Generations', language });
  expect(texts.filter((t) => /\d/.test(t))).toEqual(ticks);
});

test('the histogram\'s score range in German has a decimal comma', () => {
  const { ctx, texts } = recordingContext();
  drawHistogram(ctx, [12.25, 14.5, 19.75], { width: 300, height: 150, label: 'Score', language: 'de' });
  expect(texts).toEqual(expect.arrayContaining(['12,3', '19,8']));
});
