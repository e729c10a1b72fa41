// The history page: the machine's results files, the benchmarks of one
// counter over those files (a table, filtered by name and by verdict, shown
// a page at a time), and one benchmark in detail (a chart of the counter,
// every counter in a table). The choices are kept in the address's
// fragment, so a view can be linked. Data: window.HERDBENCH_HISTORY.
'use strict';

(() => {
  const V = HistoryView;
  const el = V.el;
  const data = window.HERDBENCH_HISTORY;
  const PAGE = 150;  // rows of the benchmark table added at a time
  const CHANGED = new Set(['R', 'I', 'W']);
  const STEPPED = new Set(['R', 'I', 'W', 'N', 'D', 'P']);

  const state = {machine: 0, counter: 0, benchmark: '', q: '', show: 'all',
                 limit: PAGE};
  let chart = null;

  const $ = (id) => document.getElementById(id);

  function machine() {
    return data.machines[state.machine];
  }

  /** The series of counter `c` of benchmark `b`, or undefined. */
  function seriesOf(b, c) {
    if (!b.byCounter) {
      b.byCounter = new Map(b.series.map((s) => [s.c, s]));
    }
    return b.byCounter.get(c);
  }

  function findBenchmark(name) {
    return machine().benchmarks.find((b) => b.name === name);
  }

  // ---- The address's fragment ---------------------------------------------

  function readHash() {
    const params = new URLSearchParams(location.hash.slice(1));
    const m = data.machines.findIndex((x) => x.machine === params.get('m'));
    state.machine = m >= 0 ? m : 0;
    const c = machine().counters.findIndex((x) => x.name === params.get('c'));
    state.counter = c >= 0 ? c : 0;
    state.benchmark = params.get('b') || '';
    state.q = params.get('q') || '';
    state.show = params.get('show') || 'all';
  }

  function writeHash() {
    const params = new URLSearchParams();
    params.set('m', machine().machine);
    const counter = machine().counters[state.counter];
    if (counter) params.set('c', counter.name);
    if (state.benchmark) params.set('b', state.benchmark);
    if (state.q) params.set('q', state.q);
    if (state.show !== 'all') params.set('show', state.show);
    try {
      history.replaceState(null, '', '#' + params.toString());
    } catch (e) {
      // Some browsers refuse to change the address of a file:// page.
    }
  }

  // ---- Machines and results files -----------------------------------------

  function renderMachines() {
    const nav = V.clear($('machines'));
    nav.append(el('span', {class: 'nav-title', text: 'Machine:'}));
    data.machines.forEach((m, i) => {
      nav.append(el('button', {
        type: 'button',
        class: i === state.machine ? 'tab active' : 'tab',
        'aria-pressed': i === state.machine ? 'true' : 'false',
        onclick: () => {
          state.machine = i;
          state.counter = 0;
          state.benchmark = '';
          state.limit = PAGE;
          renderAll();
        },
      }, m.machine + ' (' + m.runs.length + ' files)'));
    });
  }

  function pairText(pair) {
    if (!pair.comparable) {
      return 'not comparable: ' + pair.reasons.join('; ');
    }
    let text = V.count(pair.regressions, 'regression') + ', ' +
        V.count(pair.improvements, 'improvement') + ', ' +
        V.count(pair.warnings, 'warning') + '; ' +
        V.count(pair.matched, 'benchmark') + ' in both, ' + pair.added +
        ' new, ' + pair.removed + ' gone';
    if (pair.notes.length) text += '. ' + pair.notes.join('; ');
    return text;
  }

  function pairCode(pair) {
    if (!pair.comparable) return 'X';
    if (pair.regressions > 0) return 'R';
    if (pair.improvements > 0) return 'I';
    if (pair.warnings > 0) return 'W';
    return 'U';
  }

  function renderRuns() {
    const table = V.clear($('runs'));
    table.append(el('thead', {}, el('tr', {},
        ...['#', 'commit', 'date', 'kind', 'benchmarks',
            'step from the previous file (the gate)', 'suite settings',
            'file'].map((h) => el('th', {text: h})))));
    const body = el('tbody');
    machine().runs.forEach((run, i) => {
      const pair = i > 0 ? machine().pairs[i - 1] : null;
      body.append(el('tr', {},
          el('td', {text: String(i + 1)}),
          el('td', {class: 'commit', text: run.commit}),
          el('td', {class: 'nowrap', text: V.shortDate(run.date)}),
          el('td', {text: run.kind}),
          el('td', {class: 'num', text: String(run.benchmarks)}),
          el('td', {class: 'pair'},
             pair ? V.marker(pairCode(pair), '') : null,
             pair ? ' ' + pairText(pair) : 'first file'),
          el('td', {class: 'setup', text: run.setup}),
          el('td', {class: 'file', text: run.file})));
    });
    table.append(body);
    // A long history starts folded, so the benchmarks are in view.
    $('runs-section').open = machine().runs.length <= 8;
    $('runs-section').querySelector('h2').textContent =
        'Results files (' + machine().runs.length + ')';
  }

  // ---- The counter's table --------------------------------------------------

  function renderCounters() {
    const select = V.clear($('counter'));
    const groups = [
      ['Wall time (reported, never fails the gate)',
       (c) => c.name === 'real_time'],
      ['Read by the gate', (c) => c.name !== 'real_time' &&
           !['not-gated', 'suppresses-verdicts'].includes(c.gate)],
      ['Not gated', (c) => ['not-gated', 'suppresses-verdicts']
           .includes(c.gate)],
    ];
    for (const [label, test] of groups) {
      const group = el('optgroup', {label});
      machine().counters.forEach((c, i) => {
        if (!test(c)) return;
        group.append(el('option', {value: String(i),
                                   selected: i === state.counter},
                        c.name + (c.unit ? ' [' + c.unit + ']' : '')));
      });
      if (group.children.length) select.append(group);
    }
    select.value = String(state.counter);
    const c = machine().counters[state.counter];
    $('counter-info').textContent = c.name + ': unit ' + (c.unit || 'none') +
        ', gate rule ' + c.gate + '. A value is the median over the ' +
        'benchmark\u2019s successful repetitions in that file.';
  }

  function matches(b) {
    const s = seriesOf(b, state.counter);
    if (!s) return false;
    const name = b.name.toLowerCase();
    for (const word of state.q.toLowerCase().split(/\s+/)) {
      if (word && !name.includes(word)) return false;
    }
    const codes = s.s.split('');
    switch (state.show) {
      case 'changed':
        return codes.some((c) => CHANGED.has(c));
      case 'regressions':
        return codes.includes('R');
      case 'last':
        return STEPPED.has(codes[codes.length - 1]);
      default:
        return true;
    }
  }

  function valueCell(b, s, i, unit) {
    const errored = b.status[i].startsWith('errored');
    const text = s.v[i] === null && errored ? 'errored'
                                            : V.formatValue(s.v[i], unit);
    const note = (s.n || {})[String(i)];
    return el('td', {class: 'cell', title: errored ? b.status[i] : null},
              V.marker(s.s[i], note), ' ', text);
  }

  function runHeader(run, i) {
    const pair = i > 0 ? machine().pairs[i - 1] : null;
    const [commit, date, kind] = V.runLabel(run);
    return el('th', {class: 'run', title: run.file + (pair ? '\nstep: ' +
                                                      pairText(pair) : '')},
              el('span', {class: 'commit', text: commit}), el('br'),
              el('span', {class: 'nowrap', text: date}), el('br'),
              el('span', {class: 'kind', text: kind}),
              pair && !pair.comparable ? el('br') : null,
              pair && !pair.comparable ? V.marker('X', pairText(pair)) : null);
  }

  function renderMatrix() {
    const m = machine();
    const counter = m.counters[state.counter];
    const rows = m.benchmarks.filter(matches);
    const table = V.clear($('matrix'));
    table.append(el('thead', {}, el('tr', {}, el('th', {text: 'benchmark'}),
                                    ...m.runs.map(runHeader))));
    const body = el('tbody');
    for (const b of rows.slice(0, state.limit)) {
      const s = seriesOf(b, state.counter);
      const tr = el('tr', {class: b.name === state.benchmark ? 'picked' : ''},
          el('th', {class: 'name', scope: 'row'},
             el('button', {type: 'button', class: 'link',
                           onclick: () => pick(b.name)},
                ...V.breakable(b.name))),
          ...m.runs.map((run, i) => valueCell(b, s, i, counter.unit)));
      body.append(tr);
    }
    table.append(body);
    $('count').textContent = rows.length + ' of ' + m.benchmarks.length +
        ' benchmarks' + (rows.length > state.limit ? ', the first ' +
                         state.limit + ' shown' : '');
    $('more').hidden = rows.length <= state.limit;
    return rows;
  }

  // ---- One benchmark ------------------------------------------------------

  function renderDetail() {
    const m = machine();
    const b = findBenchmark(state.benchmark);
    const title = $('detail-title');
    const notes = V.clear($('detail-notes'));
    const table = V.clear($('detail'));
    if (!b) {
      title.textContent = 'Benchmark';
      $('detail-status').textContent = 'Pick a benchmark in the table.';
      if (chart) chart.destroy();
      chart = null;
      return;
    }
    title.textContent = b.name;
    const present = b.status.filter((s) => s !== '').length;
    $('detail-status').textContent = 'In ' + present + ' of ' +
        m.runs.length + ' files; ' + b.series.length + ' counters.';
    const counter = m.counters[state.counter];
    const s = seriesOf(b, state.counter);
    if (s) {
      chart = V.drawChart($('chart'), chart, m.runs, counter, s);
      for (const [i, note] of Object.entries(s.n || {})) {
        notes.append(el('li', {}, V.marker(s.s[Number(i)], ''), ' ',
                        el('span', {class: 'commit',
                                    text: m.runs[Number(i)].commit}),
                        ': ' + note));
      }
    } else if (chart) {
      chart.destroy();
      chart = null;
    }
    for (const [i, note] of Object.entries(b.notes || {})) {
      if (s && (s.n || {})[i] === note) continue;  // listed above
      notes.append(el('li', {}, V.marker(b.steps[Number(i)], ''), ' ',
                      el('span', {class: 'commit',
                                  text: m.runs[Number(i)].commit}),
                      ': ' + note));
    }
    table.append(el('thead', {}, el('tr', {}, el('th', {text: 'counter'}),
                                    ...m.runs.map(runHeader))));
    const body = el('tbody');
    body.append(el('tr', {}, el('th', {scope: 'row', text: 'status'}),
        ...b.status.map((status, i) => el('td', {class: 'cell'},
            V.marker(b.steps[i], (b.notes || {})[String(i)]), ' ',
            status === '' ? 'absent' : status))));
    for (const series of b.series) {
      const c = m.counters[series.c];
      body.append(el('tr', {class: series.c === state.counter ? 'picked' : ''},
          el('th', {scope: 'row'},
             el('button', {type: 'button', class: 'link',
                           title: 'gate rule ' + c.gate,
                           text: c.name + (c.unit ? ' [' + c.unit + ']' : ''),
                           onclick: () => setCounter(series.c)})),
          ...m.runs.map((run, i) => valueCell(b, series, i, c.unit))));
    }
    table.append(body);
  }

  // ---- Choices ------------------------------------------------------------

  function pick(name) {
    state.benchmark = name;
    renderMatrix();
    renderDetail();
    writeHash();
  }

  function setCounter(index) {
    state.counter = index;
    state.limit = PAGE;
    renderCounters();
    renderMatrix();
    renderDetail();
    writeHash();
  }

  /** The benchmark shown first: the first one of the table with a
   * regression to a value (not to an error), else the first one. */
  function defaultBenchmark(rows) {
    const regressed = rows.find((b) => {
      const s = seriesOf(b, state.counter);
      return s.s.split('').some((c, i) => c === 'R' && s.v[i] !== null);
    });
    return (regressed || rows[0] || {name: ''}).name;
  }

  function renderAll() {
    renderMachines();
    renderRuns();
    const empty = machine().counters.length === 0;
    $('matrix-section').hidden = empty;
    $('detail-section').hidden = empty;
    if (empty) return;  // every benchmark errored in every file: no values
    renderCounters();
    $('filter').value = state.q;
    $('show').value = state.show;
    const rows = renderMatrix();
    if (!findBenchmark(state.benchmark)) {
      state.benchmark = defaultBenchmark(rows);
      renderMatrix();
    }
    renderDetail();
    writeHash();
  }

  function init() {
    if (!data || data.format !== 'herdbench-history' || !data.machines ||
        !data.machines.length) {
      throw new Error('history-data.js holds no herdbench history');
    }
    readHash();
    V.legend($('legend'));
    $('counter').addEventListener('change', (e) => {
      setCounter(Number(e.target.value));
    });
    $('filter').addEventListener('input', (e) => {
      state.q = e.target.value;
      state.limit = PAGE;
      renderMatrix();
      writeHash();
    });
    $('show').addEventListener('change', (e) => {
      state.show = e.target.value;
      state.limit = PAGE;
      renderMatrix();
      writeHash();
    });
    $('more').addEventListener('click', () => {
      state.limit += PAGE;
      renderMatrix();
    });
    renderAll();
    // For readers and tests: the page has drawn everything.
    document.body.setAttribute('data-ready', '1');
  }

  init();
})();
