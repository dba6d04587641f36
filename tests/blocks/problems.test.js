'use strict';
const { workspaceToAst } = require('../../blocks/convert');
const { explainProblem } = require('../../blocks/problems');

function problemOf(workspace) {
  try {
    workspaceToAst(workspace);
  } catch (err) {
    return err;
  }
  throw new Error('expected a problem');
}

const inProgram = (block) => ({ blocks: { blocks: [{ type: 'evobot_program', id: 'p', inputs: { DO: { block } } }] } });
const procedureNamed = (name) => ({ blocks: { blocks: [{ type: 'procedures_defnoreturn', id: 'd', fields: { NAME: name } }] } });

describe('problems said to a child', () => {
  test('an empty slot names the block by its words, in the child\'s language', () => {
    const err = problemOf(inProgram({ type: 'evobot_repeat', id: 'r' }));
    expect(err.blockId).toBe('r');
    expect(explainProblem(err, 'en')).toBe('The block “repeat times” has an empty slot: put a block into it.');
    expect(explainProblem(err, 'fr')).toBe('Le bloc « répéter fois » a un emplacement vide : mets-y un bloc.');
    expect(explainProblem(problemOf(inProgram({ type: 'evobot_left_by', id: 't' })), 'de'))
      .toBe('Im Block „links drehen um“ ist eine Lücke frei: setze einen Block hinein.');
  });

  test('names and duplicate program blocks', () => {
    expect(explainProblem(problemOf(procedureNamed('Forward')), 'en')).toBe('“forward” is already one of the robot\'s words: pick another name.');
    expect(explainProblem(problemOf(procedureNamed('a+b')), 'de')).toMatch(/^„a\+b“ kann kein Name sein/);
    const two = { blocks: { blocks: [{ type: 'evobot_program', id: 'a' }, { type: 'evobot_program', id: 'b' }] } };
    expect(explainProblem(problemOf(two), 'en')).toBe('There is more than one “when the robot starts, do again and again” block: keep just one.');
  });

  test('a problem without a sentence of its own keeps its technical message', () => {
    const err = problemOf(inProgram({ type: 'controls_if', id: 'x' }));
    expect(explainProblem(err, 'de')).toBe(err.message);
  });
});
