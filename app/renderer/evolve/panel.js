'use strict';
// The evolve panel: goal, arenas, grammar, settings → the evolution worker; while it runs, a
// progress bar with time left, the live chart and the best behaviour replaying; when it ends,
// the gallery. It only renders and asks: evolution runs in the worker, replays in the sim worker.
const { parse, print } = require('../../../lang');
const { nameColourNumbers } = require('../../../lang/colours');
const { listArenas } = require('../../../sim/arenas');
const { replayRequest } = require('./team-replay');
const { builtInArenaTitle } = require('../arena-titles');
const { PANEL_HTML } = require('./panel-markup');
const { formErrorText, grammarWords } = require('./words');
const { GOALS, EXPERT_FIELDS, FieldError, defaultSettings, buildJob, timeLeft, goalOfFitness, readEvolutionForm } = require('./settings');
const { levelGrammar } = require('../../../blocks/level-grammar');
const { lockedGrammarText } = require('./locks');
const { drawFitnessChart, drawHistogram } = require('./chart');
const { renderCards, savedGallery, replaySavedGallery } = require('./gallery');
const { scoreSentence, scoreName, formatScore } = require('../score-words');
const { createReplayView } = require('./replay-view');
const { renderCompare } = require('./compare');
const { galleryFileName, gallerySheet, galleryJson, runJson, resultsCsv } = require('./export');

const GOAL_WORD = { reach: 'evGoalReach', interesting: 'evGoalInteresting', food: 'evGoalFood' };

/**
 * @param {{root: HTMLElement, t, client, sim, shippedGrammars: Object<string,string>,
 *   program: () => Object|null, workspaceJson: () => Object, level: () => string,
 *   openProgram: (ast, {arena, steps, seed, comment, evolvedFrom}) => void, download: (blob, name) => void,
 *   devicePixelRatio?: number, raf?: Function}} deps
 */
function createEvolvePanel(deps) {
  const { root, t, client, sim, shippedGrammars } = deps;
  root.innerHTML = PANEL_HTML;
  const $ = (id) => root.querySelector(`#${id}`);
  const form = $('ev-form');
  const replayView = createReplayView({
    canvas: $('ev-arena'), stage: root.querySelector('.ev-stage'), devicePixelRatio: deps.devicePixelRatio || 1, raf: deps.raf,
    // The running search's best has been watched to its end: the worker may send the next one.
    onFinished: () => state.running && state.running.shown(),
  });
  const state = { mode: 'evolve', running: null, job: null, history: [], gallery: null, result: null, compare: [], grammarName: 'toolbox', grammarEdited: false, evolution: null };
  const evolutionListeners = [];

  // Arenas: one checkbox each; the goal picks a sensible one.
  const arenaLabels = listArenas().map((arena) => {
    const label = root.ownerDocument.createElement('label');
    label.className = 'ev-arena-choice';
    label.innerHTML = '<input type="checkbox" name="ev-arena"> <span></span>';
    label.firstChild.value = arena.name;
    $('ev-arena-list').append(label);
    return { arena, text: label.lastChild };
  });
  // Titled, and numbers written, in the page's language (the app's i18n sets <html lang> before the panel relabels).
  const lang = () => root.ownerDocument.documentElement.lang;
  const labelArenas = () => {
    for (const { arena, text } of arenaLabels) text.textContent = builtInArenaTitle(arena, lang());
  };
  labelArenas();
  const grammarSelect = $('ev-grammar');
  for (const value of ['toolbox', ...Object.keys(shippedGrammars), 'file']) grammarSelect.append(new Option(value, value));
  // Shipped grammars by title, their description as the tooltip; the value stays the file stem (what a project stores).
  const labelGrammarOptions = () => {
    for (const option of grammarSelect.options) {
      if (option.value === 'toolbox') option.textContent = t('evGrammarToolbox');
      else if (option.value === 'file') option.textContent = t('evGrammarFile');
      else {
        const { title, about } = grammarWords(option.value, t);
        option.textContent = title;
        option.title = about;
      }
    }
  };
  labelGrammarOptions();

  const goal = () => form.querySelector('input[name="ev-goal"]:checked').value;
  const chosenArenas = () => [...form.querySelectorAll('input[name="ev-arena"]:checked')].map((i) => i.value);

  function useGrammar(name) {
    state.grammarName = name;
    state.grammarEdited = false;
    grammarSelect.value = name;
    $('ev-grammar-text').value = name === 'toolbox' ? levelGrammar(deps.level()).text : shippedGrammars[name];
  }

  const showDurationLabel = () => { $('ev-duration-label').textContent = t('evDurations')[Number($('ev-duration').value)]; };
  const showGoalTip = () => { $('ev-goal-tip').hidden = goal() !== 'reach'; };

  function fillDefaults() {
    const values = defaultSettings(goal(), Number($('ev-duration').value));
    for (const key of Object.keys(EXPERT_FIELDS)) $(`ev-${key}`).value = String(values[key]);
    showDurationLabel();
  }

  function chooseGoal() {
    const g = GOALS[goal()];
    for (const box of form.querySelectorAll('input[name="ev-arena"]')) box.checked = g.arenas.includes(box.value);
    useGrammar(g.grammar);
    fillDefaults();
    showGoalTip();
    replayView.showArena(g.arenas[0]);
  }

  // ---- the panel ⇄ the project's evolution section (settings.js says what each field may be)

  /**
   * Shows a project's evolution settings (checked by project-format.js) in the form.
   * @returns {Promise} settled when its saved gallery (if any) is replayed into the cards
   */
  function showEvolution(evolution) {
    abandonSearch();
    form.querySelector(`input[name="ev-goal"][value="${goalOfFitness(evolution.fitness)}"]`).checked = true;
    for (const box of form.querySelectorAll('input[name="ev-arena"]')) box.checked = evolution.arenas.includes(box.value);
    useGrammar(evolution.grammar);
    if (evolution.grammarText !== null) {
      $('ev-grammar-text').value = evolution.grammarText;
      state.grammarEdited = true;
    }
    $('ev-duration').value = String(evolution.duration);
    showDurationLabel();
    for (const key of Object.keys(EXPERT_FIELDS)) $(`ev-${key}`).value = String(evolution[key]);
    $('ev-samples').value = String(evolution.samples);
    $('ev-start-mine').checked = evolution.startFromProgram;
    $('ev-use-locks').checked = evolution.useLocks;
    $('ev-angles').checked = evolution.exploreAngles;
    $('ev-vary-start').checked = evolution.exploreStarts;
    showGoalTip();
    setMode(evolution.mode);
    showFieldError(null);
    replayView.showArena(evolution.arenas[0]);
    state.evolution = { ...evolution };
    return showSavedGallery(evolution.gallery);
  }

  let lastRestore = 0; // opening another project while cards replay: only the latest is shown
  /** The project's saved gallery replayed into the cards (or none); a running search keeps its own. */
  async function showSavedGallery(saved) {
    const ticket = ++lastRestore;
    if (state.running) return;
    let restored = { job: null, gallery: null };
    let said = t(saved ? 'evGalleryRestored' : 'evIdle');
    try {
      if (saved) restored = await replaySavedGallery(saved, sim);
    } catch (err) {
      if (!err || !err.userFacing) throw err;
      said = err.message; // the simulator could not replay a card: the settings still open
    }
    if (ticket !== lastRestore || state.running) return;
    Object.assign(state, { job: restored.job, gallery: restored.gallery, result: null, compare: [], history: [] });
    $('ev-compare').hidden = true;
    $('ev-progress').value = 0;
    $('ev-progress-text').textContent = said;
    drawChart();
    showGallery();
  }

  /** The form's fields that are fine, and the first one that is not. */
  function readForm() {
    return readEvolutionForm({
      mode: state.mode, goal: goal(), arenas: chosenArenas(), grammar: state.grammarName,
      grammarText: state.grammarEdited ? $('ev-grammar-text').value : null,
      useLocks: $('ev-use-locks').checked, startFromProgram: $('ev-start-mine').checked, duration: $('ev-duration').value,
      values: Object.fromEntries(Object.keys(EXPERT_FIELDS).map((key) => [key, $(`ev-${key}`).value])),
      samples: $('ev-samples').value, exploreAngles: $('ev-angles').checked, exploreStarts: $('ev-vary-start').checked,
    });
  }

  /** After the child changed something: tells the listeners what the project should now hold. */
  function settingsEdited() {
    const { fields, error } = readForm();
    showFieldError(error);
    report({ ...state.evolution, ...fields });
  }

  /** The project's evolution section is now `next` (when that changes anything). */
  function report(next) {
    if (JSON.stringify(next) === JSON.stringify(state.evolution)) return;
    state.evolution = next;
    for (const listener of evolutionListeners) listener({ ...next });
  }

  function setMode(mode) {
    state.mode = mode;
    $('ev-mode-evolve').setAttribute('aria-selected', String(mode === 'evolve'));
    $('ev-mode-explore').setAttribute('aria-selected', String(mode === 'explore'));
    root.querySelector('.ev-evolve-only').hidden = mode !== 'evolve';
    root.querySelector('.ev-explore-only').hidden = mode !== 'explore';
    root.querySelector('[data-ev-i18n="evGo"]').textContent = mode === 'evolve' ? t('evGo') : t('evExploreGo');
  }

  function showFieldError(err) {
    for (const input of form.querySelectorAll('[aria-invalid="true"]')) input.setAttribute('aria-invalid', 'false');
    $('ev-form-error').textContent = err ? formErrorText(err, t) : '';
    if (!err) return;
    const input = err.field && $(`ev-${err.field}`);
    if (input) {
      input.setAttribute('aria-invalid', 'true');
      if (input.closest('details')) input.closest('details').open = true;
      input.focus();
    }
  }

  /** The program text of the workspace, or a FieldError saying why there is none. */
  function myProgram() {
    const ast = deps.program();
    if (!ast || (ast.body.length === 0 && ast.procedures.length === 0)) throw new FieldError('start-mine', t('evNeedProgram'));
    return ast;
  }

  function formJob() {
    let grammarText = $('ev-grammar-text').value;
    if (state.mode === 'evolve' && $('ev-use-locks').checked) {
      const ast = myProgram();
      grammarText = lockedGrammarText(ast, deps.workspaceJson(), levelGrammar(deps.level()).object);
    }
    const values = Object.fromEntries(Object.keys(EXPERT_FIELDS).map((key) => [key, $(`ev-${key}`).value]));
    return buildJob({
      mode: state.mode, goal: goal(), arenas: chosenArenas(), grammarText, values,
      startProgram: state.mode === 'evolve' && $('ev-start-mine').checked ? print(myProgram()) : undefined,
      samples: $('ev-samples').value,
      angleProgram: state.mode === 'explore' && $('ev-angles').checked ? print(myProgram()) : undefined,
      varyStart: state.mode === 'explore' && $('ev-vary-start').checked,
    });
  }

  const fitnessKind = () => state.job.replay.fitness;
  // A behaviour's program as the level shows it: beginners read colour names, not NetLogo numbers.
  const programOf = (phenotype) => {
    const ast = parse(phenotype, { source: 'behaviour' });
    return deps.level() === 'expert' ? ast : nameColourNumbers(ast);
  };
  const programText = (entry) => print(programOf(entry.phenotype));
  // A gallery entry's score as the level says it (score-words.js): its first arena's episode.
  const entryScore = (entry) => scoreSentence({ fitness: fitnessKind(), score: entry.score, result: entry.episodes[0], arena: entry.episodes[0].arena }, deps.level(), t, lang());
  // The beginner's progress line leaves out the bare best score: the replay's caption says it in words.
  const progressWord = (key) => (deps.level() === 'expert' ? key : `${key}Beginner`);

  function progressTotal(job) {
    return job.kind === 'explore' ? job.settings.samples : (job.settings.runs || 1) * ((job.settings.generations ?? 50) + 1);
  }

  // A quick job's worker sends hundreds of generations a second: the bar, the line and the chart
  // (which redraws the whole history) show the latest once per display frame, not once per message,
  // which had kept the page's thread busy, its frames late and the Stop button slow to answer.
  const raf = deps.raf || ((fn) => requestAnimationFrame(fn));
  let unshown = null; // the latest progress not drawn yet
  let frameOpen = false;
  function onProgress(event) {
    if (event.type === 'generation') state.history.push({ run: event.run, generation: event.generation, best: event.best, mean: event.mean });
    unshown = event;
    if (frameOpen) return;
    showProgress();
    frameOpen = true;
    raf(() => {
      frameOpen = false;
      if (unshown) showProgress();
    });
  }

  function showProgress() {
    const event = unshown;
    unshown = null;
    const job = state.job;
    if (event.type === 'generation') {
      const done = state.history.length;
      const left = timeLeft(event, { runs: job.settings.runs || 1, generations: job.settings.generations ?? 50 });
      $('ev-progress').value = done / progressTotal(job);
      $('ev-progress-text').textContent = t(progressWord('evProgress'), { generation: event.generation, run: event.run + 1, best: formatScore(event.best ?? 0, lang()), left: Math.ceil(left ?? 0) });
      drawChart();
    } else if (event.type === 'explore') {
      $('ev-progress').value = event.done / event.samples;
      const left = event.done ? (event.elapsed / event.done) * (event.samples - event.done) : 0;
      $('ev-progress-text').textContent = t(progressWord('evExploreProgress'), { done: event.done, samples: event.samples, best: formatScore(event.best ?? 0, lang()), left: Math.ceil(left) });
    }
  }

  function drawChart() {
    const canvas = $('ev-chart');
    drawFitnessChart(canvas.getContext('2d'), state.history, { width: canvas.width, height: canvas.height, label: t('evGenerations'), language: lang() });
  }

  function watch(episode, phenotype, caption) {
    replayView.play(episode, state.job.replay.arenas[0]);
    $('ev-watch-caption').textContent = caption;
    $('ev-watch-program').textContent = print(programOf(phenotype));
  }

  /** The episode seed a card's first episode ran with: the search's, moved on to the card's own start pose if Explore drew one. */
  const cardSeed = (entry) => state.job.replay.seed + (entry.start || 0);

  let lastWatch = 0; // replays finish out of order: only the latest one asked for is shown
  async function watchEntry(entry) {
    const ticket = ++lastWatch;
    const { replay } = state.job;
    const episode = await sim.run(replayRequest(parse(entry.phenotype, { source: 'behaviour' }), entry.episodes[0].arena, { ...replay, seed: cardSeed(entry) }));
    if (ticket !== lastWatch) return;
    watch(episode, entry.phenotype, t('evWatching', { score: entryScore(entry) }));
  }

  function openEntry(entry) {
    const { replay } = state.job;
    const found = entry.found ? t('evFoundAt', { run: entry.found.run + 1, generation: entry.found.generation }) : '';
    const comment = t('evComment', {
      grammar: state.job.grammarLabel, goal: t(GOAL_WORD[state.job.goal]), found, score: entryScore(entry),
    });
    const ast = programOf(entry.phenotype);
    const evolvedFrom = { text: print(ast), goal: state.job.goal, arena: replay.arenas[0] };
    deps.openProgram(ast, { arena: replay.arenas[0], steps: replay.steps, seed: cardSeed(entry), team: replay.team || 1, comment, evolvedFrom });
  }

  function compareEntry(entry) {
    state.compare = [...state.compare.filter((e) => e !== entry), entry].slice(-2);
    const box = $('ev-compare');
    box.hidden = false;
    box.replaceChildren();
    const doc = root.ownerDocument;
    const heading = doc.createElement('h4');
    heading.textContent = state.compare.length < 2 ? t('evComparePickAnother') : t('evCompareTitle');
    box.append(heading);
    box.append(renderCompare(doc, state.compare, { say: entryScore, programText, pixelRatio: deps.devicePixelRatio || 1 }));
  }

  function showGallery() {
    const { top, bottom } = state.gallery || { top: [], bottom: [] };
    const scores = top.concat(bottom).map((e) => e.score);
    const actions = { t, level: deps.level(), fitness: state.job ? fitnessKind() : 'maze', scores, programText, pixelRatio: deps.devicePixelRatio || 1, onWatch: watchEntry, onOpen: openEntry, onCompare: compareEntry };
    renderCards($('ev-top'), top, actions);
    renderCards($('ev-bottom'), bottom, { ...actions, least: true });
    root.querySelector('.ev-least-head').hidden = bottom.length === 0;
    $('ev-gallery-count').textContent = state.gallery ? t('evGalleryCount', { n: top.length }) : '';
    for (const id of ['ev-export-sheet', 'ev-export-json']) $(id).disabled = top.length === 0;
    $('ev-export-run').disabled = top.length === 0 || !state.result; // a gallery reopened from a project has no run
    $('ev-export-csv').disabled = top.length === 0 || !state.result;
    const histogram = $('ev-histogram');
    histogram.hidden = !state.job || state.job.kind !== 'explore';
    if (!histogram.hidden) {
      drawHistogram(histogram.getContext('2d'), (state.result && state.result.scores) || scores, { width: histogram.width, height: histogram.height, label: scoreName(fitnessKind(), deps.level(), t), language: lang() });
    }
  }

  function finish(message) {
    state.running = null;
    unshown = null; // the end's words replace any progress still waiting for its frame
    $('ev-go').disabled = false;
    $('ev-stop').disabled = true;
    root.classList.remove('running');
    if (message.type === 'error') {
      $('ev-progress-text').textContent = '';
      // The worker names evolver settings; the child's program is the "start from my program" box.
      const field = String(message.field || '').startsWith('startPrograms') ? 'start-mine' : message.field;
      showFieldError(new FieldError(field, message.message));
      return;
    }
    state.result = message.result;
    state.gallery = message.gallery;
    $('ev-progress').value = 1;
    $('ev-progress-text').textContent = t(message.result.cancelled ? 'evStopped' : 'evFinished', { n: message.gallery.top.length });
    showGallery();
    report({ ...state.evolution, gallery: savedGallery(state.job, message.gallery) });
    const best = message.gallery.top[0];
    if (best) watchEntry(best);
  }

  function start() {
    if (state.running) return;
    let job;
    try {
      job = formJob();
    } catch (err) {
      if (!(err instanceof FieldError) && !(err && err.userFacing)) throw err;
      showFieldError(err instanceof FieldError ? err : new FieldError(null, err.message));
      return;
    }
    showFieldError(null);
    // A shipped grammar is named by its file stem, as projects and gallery files store it.
    const grammarLabel = grammarSelect.value in shippedGrammars ? grammarSelect.value : grammarSelect.selectedOptions[0].textContent;
    state.job = { ...job, goal: goal(), grammarLabel: $('ev-use-locks').checked && state.mode === 'evolve' ? t('evGrammarLocked') : grammarLabel };
    state.history = [];
    state.compare = [];
    $('ev-compare').hidden = true;
    $('ev-progress').value = 0;
    $('ev-progress-text').textContent = t('evStarting');
    drawChart();
    replayView.showArena(job.replay.arenas[0]);
    $('ev-go').disabled = true;
    $('ev-stop').disabled = false;
    root.classList.add('running');
    const ticket = ++searchTicket;
    const current = () => ticket === searchTicket;
    const ended = (message) => {
      if (current()) finish(message);
      else $('ev-go').disabled = false; // an abandoned search has stopped: the worker is free again
    };
    state.running = client.start(job, {
      onProgress: (event) => current() && onProgress(event),
      onBest: (m) => current() && watch(m.episode, m.phenotype, t('evBestSoFar', { score: scoreSentence({ fitness: fitnessKind(), score: m.fitness, result: m.episode.result, arena: state.job.replay.arenas[0] }, deps.level(), t, lang()) })),
      onDone: ended,
      onError: ended,
    });
  }

  let searchTicket = 0;
  /**
   * Another project was opened while a search ran: the search belonged to the project that was
   * closed, so it stops and its results go nowhere (they must not land in the new project).
   */
  function abandonSearch() {
    if (!state.running) return;
    searchTicket += 1;
    state.running.stop();
    state.running = null;
    $('ev-stop').disabled = true;
    root.classList.remove('running');
  }

  function stop() {
    if (!state.running) return;
    state.running.stop();
    $('ev-stop').disabled = true;
    $('ev-progress-text').textContent = t('evStopping');
  }

  form.addEventListener('submit', (event) => {
    event.preventDefault();
    start();
  });
  $('ev-stop').addEventListener('click', stop);
  for (const radio of form.querySelectorAll('input[name="ev-goal"]')) radio.addEventListener('change', chooseGoal);
  $('ev-duration').addEventListener('input', fillDefaults);
  $('ev-mode-evolve').addEventListener('click', () => { setMode('evolve'); settingsEdited(); });
  $('ev-mode-explore').addEventListener('click', () => { setMode('explore'); settingsEdited(); });
  form.addEventListener('change', (event) => { if (event.target.id !== 'ev-grammar-file') settingsEdited(); });
  $('ev-grammar-text').addEventListener('input', () => { state.grammarEdited = true; });
  grammarSelect.addEventListener('change', () => {
    if (grammarSelect.value === 'file') {
      grammarSelect.value = state.grammarName;
      $('ev-grammar-file').click();
      return;
    }
    useGrammar(grammarSelect.value);
  });
  $('ev-grammar-file').addEventListener('change', async () => {
    const file = $('ev-grammar-file').files[0];
    if (!file) return;
    $('ev-grammar-text').value = await file.text();
    state.grammarEdited = true;
    root.querySelector('.ev-teacher').open = true;
    settingsEdited();
  });
  const download = (build, kind) => async () => {
    const blob = await build();
    deps.download(blob, galleryFileName(state.job, kind));
  };
  $('ev-export-sheet').addEventListener('click', download(() => gallerySheet(root.ownerDocument, state.gallery, { say: entryScore }), 'png'));
  $('ev-export-json').addEventListener('click', download(() => galleryJson(state.job, state.gallery), 'gallery.json'));
  $('ev-export-run').addEventListener('click', download(() => runJson(state.job, state.result, state.gallery), 'run.json'));
  $('ev-export-csv').addEventListener('click', download(() => resultsCsv(state.job, state.result, state.gallery), 'results.csv'));

  chooseGoal();
  setMode('evolve');
  state.evolution = readForm().fields;

  return {
    state,
    /** True when evolution runs in a Web Worker (false only on a file:// page). */
    get usesWorker() { return client.usesWorker; },
    start,
    stop,
    showEvolution,
    /** listener(evolution) after the child changed a setting: the whole section, as the project should keep it. */
    onEvolutionChange(listener) { evolutionListeners.push(listener); },
    /** Shows the panel; the toolbox grammar follows the level the child has now. */
    open() {
      root.hidden = false;
      if (state.grammarName === 'toolbox' && !state.grammarEdited) useGrammar('toolbox');
      replayView.refit();
      drawChart();
      if (state.gallery) showGallery(); // the cards say their scores as the level now asks
    },
    close() { root.hidden = true; },
    /** Words changed language: labels that JS wrote. */
    relabel() {
      showDurationLabel();
      setMode(state.mode);
      labelArenas();
      labelGrammarOptions();
      if (state.gallery) showGallery();
    },
  };
}

module.exports = { createEvolvePanel };
