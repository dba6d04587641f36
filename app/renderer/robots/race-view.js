'use strict';
// The race view under the arena while several robots share it: who reached the goal first, who
// explored most, one row of counters per robot (so far while the replay runs, the run's own at the
// end), and which robot's heatmap the arena shows, or all robots' together.
const { standings, raceLeaders } = require('./race');
const { setProperty } = require('../dom-writes');

const COLUMNS = [
  ['raceSteps', (r) => r.steps], ['raceMoves', (r) => r.moves], ['raceTurns', (r) => r.turns],
  ['raceObstacles', (r) => r.obstaclesDetected], ['raceBumps', (r) => r.bumps],
];

/**
 * @param {{elements: {region, first, explorer, table, heatmapOf}, t, language: () => string, onHeatmap: () => void}} deps
 */
function createRaceView({ elements, t, language, onHeatmap }) {
  const doc = elements.region.ownerDocument;
  const names = (list) => new Intl.ListFormat(language(), { type: 'conjunction' }).format(list);
  let shownFor = null; // what the heatmap choice lists, as "all|name|name"
  elements.heatmapOf.addEventListener('change', onHeatmap);

  function cell(tag, text, className) {
    const node = doc.createElement(tag);
    node.textContent = text;
    if (className) node.className = className;
    return node;
  }

  function renderHeatmapChoice(robots) {
    const key = [t('heatmapAll'), ...robots.map((r) => r.name)].join('|'); // a language switch rewords it too
    if (key === shownFor) return;
    const kept = elements.heatmapOf.value;
    shownFor = key;
    elements.heatmapOf.replaceChildren(new Option(t('heatmapAll'), 'all'), ...robots.map((r, i) => new Option(r.name, String(i))));
    elements.heatmapOf.value = [...elements.heatmapOf.options].some((o) => o.value === kept) ? kept : 'all';
  }

  function renderTable(rows, finished) {
    const head = doc.createElement('tr');
    head.append(cell('th', t('raceRobot')), ...COLUMNS.map(([key]) => cell('th', t(key))), cell('th', t('raceGoal')), cell('th', t('raceCells')));
    const body = rows.map((row) => {
      const tr = doc.createElement('tr');
      tr.dataset.robot = row.name;
      const name = cell('th', '', `robot-${row.colour}`);
      name.scope = 'row';
      name.append(cell('span', '', 'robot-swatch'), cell('span', row.name));
      tr.append(name, ...COLUMNS.map(([, value]) => cell('td', String(value(row)))),
        cell('td', row.goalStep !== null ? t('raceGoalAt', { step: row.goalStep }) : t(finished ? 'raceNotReached' : 'no'), row.goalStep === null ? '' : 'yes'),
        cell('td', String(row.cells)));
      return tr;
    });
    elements.table.replaceChildren(head, ...body);
  }

  return {
    /** The heatmap the arena shows: 'all' or a robot's index. */
    get heatmapOf() { return elements.heatmapOf.value === 'all' ? 'all' : Number(elements.heatmapOf.value); },
    /**
     * @param {object} arena
     * @param {{name, colour}[]} robots the team as it is now (before a run, the rows are empty)
     * @param {{episode, index, finished}} replay
     */
    render(arena, robots, replay) {
      elements.region.hidden = false;
      const running = replay.episode && replay.episode.team;
      renderHeatmapChoice(running ? replay.episode.team : robots);
      if (!running) {
        elements.first.textContent = t('raceNotRun');
        elements.explorer.textContent = '';
        elements.table.replaceChildren();
        return;
      }
      const rows = standings(arena, replay);
      const lead = raceLeaders(rows);
      elements.first.textContent = lead.firstToGoal.length
        ? t('raceFirst', { names: names(lead.firstToGoal), step: lead.goalStep, count: lead.firstToGoal.length })
        : t(replay.finished ? 'raceNoGoal' : 'raceNoGoalYet');
      elements.explorer.textContent = lead.exploredMost.length
        ? t('raceExplorer', { names: names(lead.exploredMost), cells: lead.cells, count: lead.exploredMost.length }) : '';
      renderTable(rows, replay.finished);
    },
    /** Called every display frame of a one-robot replay: writes only when it was shown. */
    hide() {
      setProperty(elements.region, 'hidden', true);
    },
  };
}

module.exports = { createRaceView };
