// The history page's building blocks: how steps are marked, how values are
// written, elements built from text (never from markup, so no name in the
// data can inject any), and the chart of one series. history.js puts them
// together. Data: history-data.js (bench/history/history_data.h).
'use strict';

const HistoryView = (() => {
  // One entry per step code of the data (StepCode in pair_verdicts.h).
  const STEPS = {
    R: {label: 'regression', symbol: '\u2716', color: '#c62828',
        point: 'triangle'},
    I: {label: 'improvement', symbol: '\u2714', color: '#2e7d32',
        point: 'rectRot'},
    W: {label: 'warning', symbol: '!', color: '#e08a00', point: 'rect'},
    N: {label: 'n/a: NaN on one side', symbol: '?', color: '#6d6d6d',
        point: 'circle'},
    D: {label: 'new data: errored in the previous file', symbol: '+',
        color: '#1565c0', point: 'circle'},
    P: {label: 'reported, not gated (wall time, deadline misses)',
        symbol: '\u2022', color: '#0288d1', point: 'circle'},
    U: {label: 'unchanged', symbol: '=', color: '#9e9e9e', point: 'circle'},
    X: {label: 'not comparable (the gate\u2019s rules)', symbol: '\u2260',
        color: '#7b1fa2', point: 'crossRot'},
    A: {label: 'in one of the two files only', symbol: '\u2205',
        color: '#b0b0b0', point: 'circle'},
    '-': {label: 'no verdict: first file, or a counter the gate does not read',
          symbol: '', color: '#607d8b', point: 'circle'},
  };
  const LEGEND_ORDER = ['R', 'I', 'W', 'N', 'D', 'P', 'U', 'X', 'A'];

  function step(code) {
    return STEPS[code] || STEPS['-'];
  }

  /** An element with attributes, and children given as nodes or text. */
  function el(tag, attrs, ...children) {
    const node = document.createElement(tag);
    for (const [key, value] of Object.entries(attrs || {})) {
      if (value === undefined || value === null || value === false) continue;
      if (key === 'class') {
        node.className = value;
      } else if (key === 'text') {
        node.textContent = value;
      } else if (key.startsWith('on')) {
        node.addEventListener(key.slice(2), value);
      } else {
        node.setAttribute(key, value === true ? '' : String(value));
      }
    }
    for (const child of children) {
      if (child === null || child === undefined || child === false) continue;
      node.append(child instanceof Node ? child : String(child));
    }
    return node;
  }

  /** A benchmark name as text nodes with a line-break opportunity after
   * each '/', so a long name wraps between its parts. */
  function breakable(name) {
    const out = [];
    name.split('/').forEach((part, i, parts) => {
      out.push(part + (i + 1 < parts.length ? '/' : ''));
      if (i + 1 < parts.length) out.push(document.createElement('wbr'));
    });
    return out;
  }

  function clear(node) {
    while (node.firstChild) node.removeChild(node.firstChild);
    return node;
  }

  function precision4(v) {
    return String(Number(v.toPrecision(4)));
  }

  function formatSeconds(s) {
    const a = Math.abs(s);
    if (a === 0) return '0 s';
    if (a < 1e-6) return precision4(s * 1e9) + ' ns';
    if (a < 1e-3) return precision4(s * 1e6) + ' \u00b5s';
    if (a < 1) return precision4(s * 1e3) + ' ms';
    return precision4(s) + ' s';
  }

  /** A value as the tables show it; null (no value) as a dash. */
  function formatValue(v, unit) {
    if (v === null || v === undefined) return '\u2013';
    if (unit === 's') return formatSeconds(v);
    if (Number.isInteger(v) && Math.abs(v) < 1e15) return String(v);
    const a = Math.abs(v);
    if (a !== 0 && (a < 1e-3 || a >= 1e6)) return v.toExponential(3);
    return precision4(v);
  }

  /** "2026-12-22 11:26" of an ISO 8601 date as written, with its zone
   * when that is not UTC ("2026-12-22 13:26 +02:00"). */
  function shortDate(date) {
    if (date.length < 16) return date;
    const zone = /([+-]\d\d:?\d\d|Z)$/.exec(date);
    const utc = !zone || ['Z', '+00:00', '+0000', '-00:00'].includes(zone[1]);
    return date.slice(0, 10) + ' ' + date.slice(11, 16) +
        (utc ? '' : ' ' + zone[1]);
  }

  /** "1 regression", "2 regressions". */
  function count(n, noun) {
    return n + ' ' + noun + (n === 1 ? '' : 's');
  }

  /** The lines that label a results file: commit, date, kind. */
  function runLabel(run) {
    return [run.commit, shortDate(run.date), run.kind];
  }

  /** A step marker: the symbol on the step's colour, its meaning as title. */
  function marker(code, note) {
    const s = step(code);
    if (!s.symbol) return null;
    return el('span', {
      class: 'mk st-' + code,
      title: s.label + (note ? ': ' + note : ''),
      'aria-label': s.label,
      text: s.symbol,
    });
  }

  function legend(node) {
    clear(node);
    node.append(el('span', {class: 'legend-title', text: 'Step from the ' +
                                                         'previous file:'}));
    for (const code of LEGEND_ORDER) {
      node.append(el('span', {class: 'legend-item'}, marker(code, ''),
                     ' ' + STEPS[code].label));
    }
  }

  /** The chart of one series; `previous` (a Chart or null) is replaced. */
  function drawChart(canvas, previous, runs, counter, series) {
    if (previous) previous.destroy();
    const codes = series.s.split('');
    const notes = series.n || {};
    const colors = codes.map((c) => step(c).color);
    const points = codes.map((c) => step(c).point);
    const notComparable = (ctx) => codes[ctx.p1DataIndex] === 'X';
    const unit = counter.unit ? ' [' + counter.unit + ']' : '';
    return new Chart(canvas.getContext('2d'), {
      type: 'line',
      data: {
        labels: runs.map(runLabel),
        datasets: [{
          label: counter.name,
          data: series.v,
          borderColor: '#455a64',
          borderWidth: 2,
          pointRadius: 7,
          pointHoverRadius: 9,
          pointBackgroundColor: colors,
          pointBorderColor: colors,
          pointStyle: points,
          spanGaps: false,
          segment: {
            borderDash: (ctx) => notComparable(ctx) ? [6, 5] : undefined,
            borderColor: (ctx) => notComparable(ctx) ? STEPS.X.color
                                                     : undefined,
          },
        }],
      },
      options: {
        animation: false,
        responsive: true,
        maintainAspectRatio: false,
        plugins: {
          legend: {display: false},
          tooltip: {
            callbacks: {
              title: (items) => runLabel(runs[items[0].dataIndex]).join('  '),
              label: (item) => counter.name + ' = ' +
                  formatValue(item.raw, counter.unit),
              afterLabel: (item) => {
                const i = item.dataIndex;
                if (i === 0) return 'first file';
                const note = notes[String(i)];
                return step(codes[i]).label + (note ? ': ' + note : '');
              },
            },
          },
        },
        scales: {
          x: {ticks: {autoSkip: true, maxRotation: 0}},
          y: {
            title: {display: true, text: counter.name + unit},
            ticks: {callback: (v) => formatValue(v, counter.unit)},
          },
        },
      },
    });
  }

  return {STEPS, step, el, breakable, clear, formatValue, shortDate,
          count, runLabel, marker, legend, drawChart};
})();
