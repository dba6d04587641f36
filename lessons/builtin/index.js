'use strict';
// The built-in lessons, in the order the app offers them (docs/lessons.md). They are plain lesson
// files, validated like a teacher's the first time they are asked for.
const { validateLesson } = require('../format');

const FILES = {
  '01-first-moves.json': require('./01-first-moves.json'),
  '02-walls.json': require('./02-walls.json'),
  '03-follow-the-line.json': require('./03-follow-the-line.json'),
  '04-stay-on-your-colour.json': require('./04-stay-on-your-colour.json'),
  '05-evolution-solves-a-maze.json': require('./05-evolution-solves-a-maze.json'),
  '06-surprising-behaviours.json': require('./06-surprising-behaviours.json'),
  '07-play-on-the-robot.json': require('./07-play-on-the-robot.json'),
  '08-calibrate.json': require('./08-calibrate.json'),
};

let lessons = null;
/** The built-in lessons, validated and normalised, each with the file it came from. */
function builtInLessons() {
  if (!lessons) lessons = Object.entries(FILES).map(([file, doc]) => ({ file, ...validateLesson(doc, `lessons/builtin/${file}`) }));
  return lessons;
}

module.exports = { builtInLessons, BUILT_IN_FILES: Object.keys(FILES) };
