// The page: a scenario, sliders that change it by key path (the overrides `flexarm sweep` and
// fa.run take), and on every change the whole run again through window.flexarm (web/api.js), its
// plots (uPlot), the bent arm drawn from the model's own mode shapes, the closed-loop modes along
// the run and the shaper's sensitivity curve. window.flexarmPage exposes the state to the tests
// (tests/web/test_page.mjs).
/* global flexarm, uPlot */
'use strict';

(function () {
  const shipped = JSON.parse(document.getElementById('shipped-scenarios').textContent);
  const $ = (id) => document.getElementById(id);
  const colours = ['#1f5fbf', '#d1495b', '#2a9d4b', '#8e44ad', '#e08e0b', '#16a0a0'];
  const sliderBox = $('sliders');
  const drawingBox = $('drawing');

  const page = {
    runs: 0,            // completed runs (a test waits for it to move)
    lastRunMs: null,    // the last flexarm.run call, ms
    scenario: null,     // {name, text}
    base: null,         // flexarm.describe of the scenario as given
    result: null,       // the last flexarm.run result
    overrides: {},      // the last run's overrides
    error: null,        // the last error's message
    plots: {},          // uPlot instances by name
    controls: {},       // the sliders' state by key
  };
  window.flexarmPage = page;

  // ---- Formatting ----------------------------------------------------------------------------

  function fmt(value, digits = 4) {
    if (value === null || value === undefined || Number.isNaN(value)) {
      return '—';
    }
    if (typeof value !== 'number') {
      return String(value);
    }
    if (value === 0) {
      return '0';
    }
    const magnitude = Math.abs(value);
    if (magnitude >= 1e5 || magnitude < 1e-3) {
      return value.toExponential(digits - 1);
    }
    return Number(value.toPrecision(digits)).toString();
  }

  function niceFactor(value) {
    // The 1-2-5 number at or below value, at least 1.
    if (!(value > 1 && Number.isFinite(value))) {
      return 1;
    }
    const exponent = Math.floor(Math.log10(value));
    for (const mantissa of [5, 2, 1]) {
      if (mantissa * 10 ** exponent <= value) {
        return mantissa * 10 ** exponent;
      }
    }
    return 10 ** exponent;
  }

  function message(kind, text) {
    const p = document.createElement('p');
    p.className = kind;
    p.textContent = text;
    $('messages').appendChild(p);
  }

  function setStatus(text, bad) {
    $('status').textContent = text;
    $('status').classList.toggle('error', Boolean(bad));
  }

  // ---- Sliders -------------------------------------------------------------------------------

  // A slider on a linear or logarithmic scale over [min, max]; onChange is called on input.
  function slider(parent, key, label, {min, max, value, log = false, unit = '', show = fmt, step, onInput = scheduleRun}) {
    const box = document.createElement('div');
    box.className = 'slider';
    const name = document.createElement('label');
    name.textContent = label;
    const shown = document.createElement('span');
    shown.className = 'value';
    const input = document.createElement('input');
    input.type = 'range';
    input.id = 'slider-' + key.replace(/[^a-z0-9]+/gi, '-');
    input.min = 0;
    input.max = 1000;
    input.step = 1;
    name.htmlFor = input.id;
    const toValue = (position) => {
      const f = position / 1000;
      let v = log ? min * (max / min) ** f : min + (max - min) * f;
      if (step) {
        v = Math.round(v / step) * step;
      }
      return Number(v.toPrecision(6));
    };
    const toPosition = (v) => {
      const f = log ? Math.log(v / min) / Math.log(max / min) : (v - min) / (max - min);
      return Math.round(1000 * Math.min(1, Math.max(0, f)));
    };
    const control = {
      input,
      box,
      initial: value,
      value,
      set(v) {
        control.value = v;
        input.value = toPosition(v);
        shown.textContent = show(v) + (unit ? ' ' + unit : '');
      },
      enable(on) {
        input.disabled = !on;
        box.classList.toggle('disabled', !on);
      },
    };
    input.addEventListener('input', () => {
      control.value = toValue(Number(input.value));
      shown.textContent = show(control.value) + (unit ? ' ' + unit : '');
      onInput();
    });
    box.append(name, shown, input);
    parent.appendChild(box);
    control.set(value);
    page.controls[key] = control;
    return control;
  }

  function checkbox(parent, key, label, checked, onChange) {
    const wrap = document.createElement('label');
    wrap.className = 'row auto';
    const input = document.createElement('input');
    input.type = 'checkbox';
    input.id = 'check-' + key;
    input.checked = checked;
    input.addEventListener('change', onChange);
    wrap.append(input, document.createTextNode(label));
    parent.appendChild(wrap);
    page.controls[key] = {input, initial: checked};
    return input;
  }

  function get(tree, path) {
    let node = tree;
    for (const part of path) {
      if (node === null || typeof node !== 'object' || !(part in node)) {
        return undefined;
      }
      node = node[part];
    }
    return node;
  }

  // The controls a scenario offers: payload, gains, EI per link, the move's duration, the shaper.
  function buildControls() {
    sliderBox.textContent = '';
    drawingBox.textContent = '';
    page.controls = {};
    const base = page.base;
    const tree = base.tree;
    const payload = base.payload_mass;
    slider(sliderBox, 'payload', 'payload mass', {min: 0, max: Math.max(0.5, 4 * payload), value: payload, unit: 'kg', step: 0.001});

    const law = base.control;
    for (const gain of ['kp', 'kd']) {
      const values = get(tree, ['control', gain]);
      if ((law === 'pd' || law === 'pd_deflection') && Array.isArray(values)) {
        values.forEach((v, i) => {
          const unit = gain === 'kp' ? 'N m/rad' : 'N m s/rad';
          const lo = v > 0 ? v / 5 : 0;
          const hi = v > 0 ? v * 5 : 100;
          slider(sliderBox, `${gain}${i}`, `${gain} joint ${i + 1}`, {min: Math.max(lo, 1e-6), max: hi, value: v, log: v > 0, unit});
        });
      }
    }
    base.links.forEach((link, i) => {
      if (link.modes > 0) {
        slider(sliderBox, `ei${i}`, `EI of link ${i + 1} (× the scenario's ${fmt(link.flexural_rigidity)} N m²)`,
               {min: 0.25, max: 4, value: 1, log: true, unit: '×', show: (f) => `${fmt(f, 3)} → ${fmt(f * link.flexural_rigidity)} N m²`});
      }
    });
    const segments = get(tree, ['trajectory', 'segments']);
    const durations = Array.isArray(segments) ? segments.map((s) => (typeof s.duration === 'number' ? s.duration : null)) : [];
    if (durations.length > 0 && durations.every((d) => d !== null)) {
      const total = durations.reduce((a, b) => a + b, 0);
      slider(sliderBox, 'duration', `duration of the move (the scenario's ${fmt(total)} s)`,
             {min: 0.4, max: 2.5, value: 1, log: true, show: (f) => `${fmt(f, 3)}× → ${fmt(f * total)} s`});
    }
    if (base.trajectory !== false && get(tree, ['trajectory']) !== undefined) {
      const box = document.createElement('label');
      box.className = 'row';
      box.textContent = 'shaper ';
      const select = document.createElement('select');
      select.id = 'shaper-type';
      for (const type of ['none'].concat(base.shaper_types.filter((t) => !t.includes('<')))) {
        const option = document.createElement('option');
        option.value = type;
        option.textContent = type;
        select.appendChild(option);
      }
      const given = String(get(tree, ['shaper', 'type']) || 'none').toLowerCase();
      select.value = given;
      select.addEventListener('change', () => {
        updateShaperControls();
        scheduleRun();
      });
      box.appendChild(select);
      sliderBox.appendChild(box);
      page.controls.shaperType = {input: select, initial: given};
      const frequency = get(tree, ['shaper', 'frequency']);
      const fixed = typeof frequency === 'number';
      checkbox(sliderBox, 'auto', 'frequency auto (the lowest link mode along the path)', !fixed, () => {
        updateShaperControls();
        scheduleRun();
      });
      slider(sliderBox, 'frequency', 'shaper frequency', {min: 0.1, max: 20, value: fixed ? frequency : 2, log: true, unit: 'Hz'});
      updateShaperControls();
    }
    checkbox(drawingBox, 'autoMagnification', 'deflections magnified automatically', true, () => {
      page.controls.magnification.enable(!page.controls.autoMagnification.input.checked);
      drawArm();
    });
    const magnification = slider(drawingBox, 'magnification', 'magnification of the deflections',
                                 {min: 1, max: 1000, value: 1, log: true, unit: '×', show: (v) => fmt(v, 3), onInput: drawArm});
    magnification.enable(false);
  }

  function updateShaperControls() {
    const type = page.controls.shaperType.input.value;
    const auto = page.controls.auto.input;
    auto.disabled = type === 'none';
    page.controls.frequency.enable(type !== 'none' && !auto.checked);
  }

  // The overrides of the controls that differ from the scenario, by key path.
  function currentOverrides() {
    const base = page.base;
    const tree = base.tree;
    const c = page.controls;
    const out = {};
    if (c.payload.value !== c.payload.initial) {
      out['arm.payload.mass'] = c.payload.value;
    }
    for (const gain of ['kp', 'kd']) {
      const values = get(tree, ['control', gain]);
      if (Array.isArray(values) && values.some((v, i) => c[`${gain}${i}`] && c[`${gain}${i}`].value !== v)) {
        out[`control.${gain}`] = values.map((v, i) => (c[`${gain}${i}`] ? c[`${gain}${i}`].value : v));
      }
    }
    base.links.forEach((link, i) => {
      const control = c[`ei${i}`];
      if (!control || control.value === 1) {
        return;
      }
      const given = get(tree, ['arm', 'links', i]) || {};
      if (typeof given.youngs_modulus === 'number') {
        out[`arm.links[${i}].youngs_modulus`] = given.youngs_modulus * control.value;
      } else {
        out[`arm.links[${i}].flexural_rigidity`] = link.flexural_rigidity * control.value;
      }
    });
    if (c.duration && c.duration.value !== 1) {
      const f = c.duration.value;
      const segments = tree.trajectory.segments;
      let total = 0;
      segments.forEach((segment, k) => {
        out[`trajectory.segments[${k}].duration`] = segment.duration * f;
        total += segment.duration;
      });
      const simulated = get(tree, ['simulation', 'duration']);
      if (typeof simulated === 'number') {
        // Keep the time the scenario leaves after the move.
        out['simulation.duration'] = simulated + (f - 1) * total;
      }
    }
    if (c.shaperType) {
      const type = c.shaperType.input.value;
      const given = String(get(tree, ['shaper', 'type']) || 'none').toLowerCase();
      if (type !== given) {
        out['shaper.type'] = type;
      }
      if (type !== 'none') {
        const frequency = c.auto.input.checked ? 'auto' : c.frequency.value;
        if (frequency !== (get(tree, ['shaper', 'frequency']) ?? 'auto')) {
          out['shaper.frequency'] = frequency;
        }
      }
    }
    return out;
  }

  // ---- Runs ----------------------------------------------------------------------------------

  let pending = false;
  function scheduleRun() {
    if (!pending) {
      pending = true;
      requestAnimationFrame(() => {
        pending = false;
        runNow();
      });
    }
  }

  let armShape = null;
  function runNow() {
    const {name, text} = page.scenario;
    const overrides = currentOverrides();
    $('messages').textContent = '';
    let result;
    const start = performance.now();
    try {
      result = flexarm.run(text, {source: name, overrides});
    } catch (error) {
      page.error = error.message;
      message('error', error.message);
      setStatus(`${name}: refused`, true);
      page.runs += 1;
      return;
    }
    const elapsed = performance.now() - start;
    page.error = null;
    page.result = result;
    page.overrides = overrides;
    page.lastRunMs = elapsed;
    const summary = result.summary;
    for (const warning of summary.warnings || []) {
      message('warning', `warning: ${name}: ${warning}`);
    }
    if (!summary.complete) {
      message('error', `${name}: ${summary.message}`);
    }
    const changed = Object.keys(overrides).length;
    setStatus(`${name}${changed ? ` with ${changed} change${changed > 1 ? 's' : ''}` : ''}: ` +
              `${summary.complete ? 'complete' : 'INCOMPLETE'}, ${summary.rows} rows to t = ${fmt(summary.time_reached)} s ` +
              `in ${elapsed.toFixed(1)} ms in this page (${summary.integrator.steps} steps)`, !summary.complete);
    if (armShape) {
      armShape.dispose();
    }
    armShape = flexarm.arm(text, {source: name, overrides});
    prepareFrames();
    updatePlots();
    updateFigures();
    drawArm();
    page.runs += 1;
  }

  function column(name) {
    return page.result.columns[name];
  }

  // ---- Plots ---------------------------------------------------------------------------------

  function plotSize(element) {
    return {width: Math.max(320, element.clientWidth || 460), height: 240};
  }

  // A plot of series against one x, recreated when its series change, else given new data.
  function linePlot(key, element, xLabel, series, data, extra = {}) {
    const signature = JSON.stringify(series.map((s) => s.label)) + JSON.stringify(extra.mode || 1);
    const existing = page.plots[key];
    if (existing && existing.signature === signature) {
      existing.setData(data);
      return existing;
    }
    if (existing) {
      existing.destroy();
    }
    element.textContent = '';
    const options = Object.assign({
      ...plotSize(element),
      scales: {x: {time: false}},
      axes: [{label: xLabel}, {}],
      legend: {live: false},
      series: [{label: xLabel}].concat(series.map((s, i) => Object.assign({stroke: colours[i % colours.length], width: 1.5}, s))),
    }, extra);
    const plot = new uPlot(options, data, element);
    plot.signature = signature;
    page.plots[key] = plot;
    return plot;
  }

  function scaled(values, factor) {
    const out = new Float64Array(values.length);
    for (let i = 0; i < values.length; i += 1) {
      out[i] = values[i] * factor;
    }
    return out;
  }

  // An x-y curve with at most `most` points (every k-th row, the last kept): uPlot's line paths
  // decimate a series of more than four points per pixel as if x were sorted, which a path is not.
  function thinned(xs, ys, most = 600) {
    const stride = Math.max(1, Math.ceil(xs.length / most));
    const count = Math.ceil(xs.length / stride) + ((xs.length - 1) % stride === 0 ? 0 : 1);
    const outX = new Float64Array(count);
    const outY = new Float64Array(count);
    let k = 0;
    for (let i = 0; i < xs.length; i += stride) {
      outX[k] = xs[i];
      outY[k] = ys[i];
      k += 1;
    }
    if (k < count) {
      outX[k] = xs[xs.length - 1];
      outY[k] = ys[ys.length - 1];
    }
    return [outX, outY];
  }

  function updatePlots() {
    const result = page.result;
    const t = column('t');
    const links = page.base.links.length;
    const deg = 180 / Math.PI;

    // The tip path: x against y (uPlot's mode 2, each series its own x and y).
    const pathSeries = [{label: 'tip', stroke: colours[0], paths: uPlot.paths.linear(), points: {show: false}}];
    const pathData = [null, thinned(column('x'), column('y'))];
    if (column('x_ref')) {
      pathSeries.unshift({label: 'desired', stroke: '#999', dash: [4, 4], paths: uPlot.paths.linear(), points: {show: false}});
      pathData.splice(1, 0, thinned(column('x_ref'), column('y_ref')));
    }
    const pathElement = $('plot-path');
    const pathSignature = JSON.stringify(pathSeries.map((s) => s.label));
    if (page.plots.path && page.plots.path.signature === pathSignature) {
      page.plots.path.setData(pathData);
    } else {
      if (page.plots.path) {
        page.plots.path.destroy();
      }
      pathElement.textContent = '';
      const plot = new uPlot({
        ...plotSize(pathElement),
        mode: 2,
        scales: {x: {time: false, auto: true}, y: {auto: true}},
        axes: [{label: 'x (m)'}, {label: 'y (m)'}],
        legend: {live: false},
        cursor: {drag: {x: false, y: false}},
        series: [{}].concat(pathSeries.map((s) => Object.assign({width: 1.5}, s))),
      }, pathData, pathElement);
      plot.signature = pathSignature;
      page.plots.path = plot;
    }

    const deflections = [];
    const thetas = [];
    const torques = [];
    for (let i = 1; i <= links; i += 1) {
      deflections.push(scaled(column(`tip_deflection_${i}`), 1e3));
      thetas.push(scaled(column(`theta_${i}`), deg));
      torques.push(column(`torque_${i}`));
    }
    linePlot('deflection', $('plot-deflection'), 't (s)',
             deflections.map((_, i) => ({label: `link ${i + 1}`})), [t].concat(deflections));
    const thetaSeries = [];
    const thetaData = [t];
    for (let i = 1; i <= links; i += 1) {
      thetaSeries.push({label: `θ${i}`, stroke: colours[(i - 1) % colours.length]});
      thetaData.push(thetas[i - 1]);
      if (column(`theta_ref_${i}`)) {
        thetaSeries.push({label: `θ${i} command`, stroke: colours[(i - 1) % colours.length], dash: [5, 4], width: 1});
        thetaData.push(scaled(column(`theta_ref_${i}`), deg));
      }
    }
    linePlot('theta', $('plot-theta'), 't (s)', thetaSeries, thetaData);
    linePlot('torque', $('plot-torque'), 't (s)', torques.map((_, i) => ({label: `joint ${i + 1}`})), [t].concat(torques));
    updateModesPlot();
    updateSensitivityPlot();
  }

  // The closed-loop modes (`flexarm modes`) at configurations along the run: the commanded hub
  // angles where there is a command, else the simulated ones, at 25 times up to the command's rest.
  function updateModesPlot() {
    const result = page.result;
    const summary = result.summary;
    const t = column('t');
    const links = page.base.links.length;
    const end = summary.trajectory ? Math.min(summary.time_reached, summary.trajectory.motion_time) : summary.time_reached;
    const samples = 25;
    const times = [];
    const configurations = [];
    for (let k = 0; k < samples; k += 1) {
      const wanted = (end * k) / (samples - 1);
      let row = Math.round((wanted / Math.max(summary.time_reached, 1e-12)) * (t.length - 1));
      row = Math.min(t.length - 1, Math.max(0, row));
      const theta = [];
      for (let i = 1; i <= links; i += 1) {
        const reference = column(`theta_ref_${i}`);
        theta.push((reference || column(`theta_${i}`))[row]);
      }
      times.push(t[row]);
      configurations.push(theta);
    }
    let analyses;
    try {
      analyses = flexarm.modes(page.scenario.text, configurations, {source: page.scenario.name, overrides: page.overrides});
    } catch (error) {
      message('warning', `modes: ${error.message}`);
      return;
    }
    const count = Math.min(4, Math.max(0, ...analyses.map((a) => a.modes.length)));
    const data = [Float64Array.from(times)];
    const series = [];
    for (let m = 0; m < count; m += 1) {
      data.push(analyses.map((a) => (a.modes[m] ? a.modes[m].frequency_hz : null)));
      series.push({label: `mode ${m + 1}`, points: {show: true, size: 4}});
    }
    page.modesAlong = {times, analyses};
    linePlot('modes', $('plot-modes'), 't (s)', series, data);
  }

  function updateSensitivityPlot() {
    const summary = page.result.summary;
    const shaper = summary.shaper;
    const tree = page.base.tree;
    let curve;
    let label;
    if (shaper && shaper.type !== 'none') {
      const parts = shaper.part_frequencies_hz || [];
      const frequencies = parts.length > 0 && parts[0].length > 1 ? parts[0] : [shaper.frequency_hz];
      const options = {range: [0, 2.5], points: 251};
      const tolerance = get(tree, ['shaper', 'tolerance']);
      const band = get(tree, ['shaper', 'band']);
      if (typeof tolerance === 'number') {
        options.tolerance = tolerance;
      }
      if (shaper.type === 'si' && Array.isArray(band)) {
        options.band = band;
      }
      try {
        curve = flexarm.sensitivity(shaper.type, frequencies, shaper.damping_ratio, options);
      } catch (error) {
        message('warning', `sensitivity: ${error.message}`);
        return;
      }
      label = `${shaper.type} at ${fmt(shaper.frequency_hz)} Hz, ζ ${fmt(shaper.damping_ratio, 3)}`;
    } else {
      // Unshaped: a single impulse leaves every mode's vibration as it is.
      const ratios = new Float64Array(251).map((_, i) => (2.5 * i) / 250);
      curve = {frequency_ratio: ratios, residual_vibration: new Float64Array(251).fill(1)};
      label = 'unshaped';
    }
    page.sensitivity = curve;
    linePlot('sensitivity', $('plot-sensitivity'), 'frequency ratio ω / ω design',
             [{label}], [curve.frequency_ratio, curve.residual_vibration],
             {scales: {x: {time: false}, y: {auto: false, range: [0, 1.05]}}});
  }

  // ---- Figures of merit ----------------------------------------------------------------------

  function updateFigures() {
    const summary = page.result.summary;
    const rows = [];
    const group = (title) => rows.push([title, null, true]);
    const add = (label, value) => rows.push([label, value, false]);
    const mm = (v) => (v === null || v === undefined ? null : v * 1e3);
    group('Run');
    add('complete', summary.complete ? 'yes' : `no: ${summary.message}`);
    add('run in this page (ms)', page.lastRunMs);
    add('integration steps', summary.integrator.steps);
    group('Peaks');
    (summary.max_abs_tip_deflection || []).forEach((v, i) => add(`max |tip deflection| link ${i + 1} (mm)`, mm(v)));
    (summary.max_abs_torque || []).forEach((v, i) => add(`max |torque| joint ${i + 1} (N m)`, v));
    (summary.max_abs_root_moment || []).forEach((v, i) => add(`max |root moment| link ${i + 1} (N m)`, v));
    if (summary.tracking && summary.tracking.segments) {
      group('Error to the path');
      summary.tracking.segments.forEach((s, k) => {
        add(`segment ${k + 1} (${s.type}): to the path (mm)`, mm(s.max_error_to_path));
        add(`segment ${k + 1}: to the command (mm)`, mm(s.max_error_to_command));
      });
    }
    if (summary.residual) {
      group('Residual vibration (after the command rests)');
      add('max tip distance from the end (mm)', mm(summary.residual.max_tip_distance));
      (summary.residual.max_abs_tip_deflection || []).forEach((v, i) => add(`max |tip deflection| link ${i + 1} (mm)`, mm(v)));
      add('settling time (s)', summary.settling_time);
    }
    if (summary.shaper) {
      group('Shaper');
      const s = summary.shaper;
      add('type', s.type);
      if (s.type !== 'none') {
        add('frequency at the start (Hz)', s.frequency_hz);
        if (Array.isArray(s.frequency_range_hz)) {
          add('along the path (Hz)', `${fmt(s.frequency_range_hz[0])} – ${fmt(s.frequency_range_hz[1])}`);
        }
        add('damping ratio', s.damping_ratio);
        add('impulses', s.impulses);
      }
      add('added motion time (s)', s.added_motion_time);
      if (summary.trajectory) {
        add('motion time (s)', summary.trajectory.motion_time);
      }
    }
    const body = $('figures').tBodies[0];
    body.textContent = '';
    for (const [label, value, isGroup] of rows) {
      const tr = document.createElement('tr');
      const th = document.createElement('th');
      th.textContent = label;
      tr.appendChild(th);
      if (isGroup) {
        tr.className = 'group';
        th.colSpan = 2;
      } else {
        const td = document.createElement('td');
        td.textContent = fmt(value);
        tr.appendChild(td);
      }
      body.appendChild(tr);
    }
  }

  // ---- The arm -------------------------------------------------------------------------------

  const view = {bounds: null, magnification: 1, time: 0, playing: true, lastFrame: null, coordinates: []};

  // The drawing's bounds (the base, the tip's path and the arm at a few times) and the automatic
  // magnification: a 1-2-5 factor that shows the largest deflection as a tenth of the reach.
  function prepareFrames() {
    const base = page.base;
    const names = base.coordinate_names;
    view.coordinates = names.map((name) => column(name));
    const reach = base.links.reduce((sum, link) => sum + link.length, 0);
    const peak = Math.max(1e-12, ...page.result.summary.max_abs_tip_deflection.map((v) => Math.abs(v || 0)));
    view.autoMagnification = niceFactor((0.1 * reach) / peak);
    let minX = 0;
    let maxX = 0;
    let minY = 0;
    let maxY = 0;
    const include = (x, y) => {
      minX = Math.min(minX, x);
      maxX = Math.max(maxX, x);
      minY = Math.min(minY, y);
      maxY = Math.max(maxY, y);
    };
    const t = column('t');
    for (let k = 0; k <= 24; k += 1) {
      const row = Math.round(((t.length - 1) * k) / 24);
      const points = armShape.points(qAt(row), 9, 1);
      for (let p = 0; p < points.length; p += 2) {
        include(points[p], points[p + 1]);
      }
    }
    const pad = 0.08 * Math.max(maxX - minX, maxY - minY, 1e-6);
    view.bounds = {minX: minX - pad, maxX: maxX + pad, minY: minY - pad, maxY: maxY + pad};
    view.time = Math.min(view.time, t[t.length - 1]);
  }

  function qAt(row) {
    return view.coordinates.map((values) => values[row]);
  }

  function rowAt(time) {
    const t = column('t');
    const step = t.length > 1 ? t[1] - t[0] : 1;
    return Math.min(t.length - 1, Math.max(0, Math.round((time - t[0]) / step)));
  }

  function drawArm() {
    if (!page.result || !armShape) {
      return;
    }
    const canvas = $('arm');
    const context = canvas.getContext('2d');
    const {minX, maxX, minY, maxY} = view.bounds;
    const scale = Math.min(canvas.width / (maxX - minX), canvas.height / (maxY - minY));
    const offsetX = (canvas.width - scale * (maxX - minX)) / 2;
    const offsetY = (canvas.height - scale * (maxY - minY)) / 2;
    const px = (x) => offsetX + (x - minX) * scale;
    const py = (y) => canvas.height - offsetY - (y - minY) * scale;
    const auto = page.controls.autoMagnification.input.checked;
    const magnification = auto ? view.autoMagnification : page.controls.magnification.value;
    if (auto) {
      page.controls.magnification.set(magnification);
    }
    $('magnification-note').textContent = `deflections × ${fmt(magnification, 3)}; the tip's trace true to scale`;
    context.clearRect(0, 0, canvas.width, canvas.height);

    const polyline = (xs, ys, end, colour, width, dash) => {
      context.beginPath();
      context.setLineDash(dash || []);
      context.strokeStyle = colour;
      context.lineWidth = width;
      const stride = Math.max(1, Math.floor(end / 1500));
      for (let i = 0; i <= end; i += stride) {
        const x = px(xs[i]);
        const y = py(ys[i]);
        if (i === 0) {
          context.moveTo(x, y);
        } else {
          context.lineTo(x, y);
        }
      }
      context.stroke();
      context.setLineDash([]);
    };
    const row = rowAt(view.time);
    const x = column('x');
    const y = column('y');
    if (column('x_ref')) {
      polyline(column('x_ref'), column('y_ref'), x.length - 1, '#b8b8b8', 1.5, [5, 5]);
    }
    polyline(x, y, row, colours[1], 1);

    const links = page.base.links.length;
    const points = armShape.points(qAt(row), 25, magnification);
    const perLink = points.length / 2 / links;
    context.lineCap = 'round';
    for (let i = 0; i < links; i += 1) {
      context.beginPath();
      context.strokeStyle = i % 2 === 0 ? '#2b3a55' : '#4f6d9a';
      context.lineWidth = 5;
      for (let k = 0; k < perLink; k += 1) {
        const p = 2 * (i * perLink + k);
        if (k === 0) {
          context.moveTo(px(points[p]), py(points[p + 1]));
        } else {
          context.lineTo(px(points[p]), py(points[p + 1]));
        }
      }
      context.stroke();
      const root = 2 * i * perLink;
      context.beginPath();
      context.fillStyle = '#e9eef6';
      context.strokeStyle = '#2b3a55';
      context.lineWidth = 2;
      context.arc(px(points[root]), py(points[root + 1]), i === 0 ? 8 : 6, 0, 2 * Math.PI);
      context.fill();
      context.stroke();
    }
    const tip = points.length - 2;
    context.beginPath();
    context.fillStyle = colours[1];
    context.arc(px(points[tip]), py(points[tip + 1]), 4.5, 0, 2 * Math.PI);
    context.fill();
    const t = column('t');
    $('time').value = Math.round((1000 * view.time) / Math.max(t[t.length - 1], 1e-12));
    $('time-label').textContent = `t = ${view.time.toFixed(3)} s`;
  }

  function animate(now) {
    if (view.playing && page.result) {
      const t = column('t');
      const end = t[t.length - 1];
      if (view.lastFrame !== null) {
        view.time += (now - view.lastFrame) / 1000;
        if (view.time > end) {
          view.time = 0;
        }
      }
      drawArm();
    }
    view.lastFrame = now;
    requestAnimationFrame(animate);
  }

  $('play').addEventListener('click', () => {
    view.playing = !view.playing;
    $('play').textContent = view.playing ? 'pause' : 'play';
  });
  $('time').addEventListener('input', () => {
    if (!page.result) {
      return;
    }
    const t = column('t');
    view.time = (Number($('time').value) / 1000) * t[t.length - 1];
    view.playing = false;
    $('play').textContent = 'play';
    drawArm();
  });

  // ---- Files ---------------------------------------------------------------------------------

  // Each link gets its file when clicked (a Blob URL: no network, works from file://).
  function offer(link, make, type) {
    link.addEventListener('click', (event) => {
      if (!page.result && link.id !== 'download-scenario') {
        event.preventDefault();
        return;
      }
      try {
        const text = make();
        if (link.href.startsWith('blob:')) {
          URL.revokeObjectURL(link.href);
        }
        link.href = URL.createObjectURL(new Blob([text], {type}));
      } catch (error) {
        event.preventDefault();
        message('error', error.message);
      }
    });
  }
  offer($('download-scenario'), () => flexarm.scenarioText(page.scenario.text, {source: page.scenario.name, overrides: currentOverrides()}), 'application/yaml');
  offer($('download-timeseries'), () => flexarm.timeseriesCsv(page.result), 'text/csv');
  offer($('download-summary'), () => page.result.summaryText, 'application/json');

  // ---- Scenarios -----------------------------------------------------------------------------

  function loadScenario(name, text) {
    $('messages').textContent = '';
    let base;
    try {
      base = flexarm.describe(text, {source: name});
    } catch (error) {
      page.error = error.message;
      message('error', error.message);
      setStatus(`${name}: refused`, true);
      page.runs += 1;
      return false;
    }
    page.scenario = {name, text};
    page.base = base;
    base.trajectory = get(base.tree, ['trajectory']) !== undefined;
    $('scenario-text').value = text;
    $('scenario-name').value = name;
    $('download-scenario').download = name;
    buildControls();
    runNow();
    return true;
  }
  page.loadScenario = loadScenario;
  page.run = runNow;
  page.currentOverrides = currentOverrides;

  const select = $('scenario-select');
  for (const scenario of shipped) {
    const option = document.createElement('option');
    option.value = scenario.name;
    option.textContent = scenario.name;
    select.appendChild(option);
  }
  select.addEventListener('change', () => {
    const chosen = shipped.find((s) => s.name === select.value);
    loadScenario(chosen.name, chosen.text);
  });
  $('run-pasted').addEventListener('click', () => {
    loadScenario($('scenario-name').value || 'pasted.yaml', $('scenario-text').value);
  });
  $('reset').addEventListener('click', () => {
    loadScenario(page.scenario.name, page.scenario.text);
  });

  flexarm.ready.then(() => {
    document.querySelectorAll('#version, .version').forEach((e) => {
      e.textContent = flexarm.version;
    });
    const first = shipped.find((s) => s.name === 'semicircle_flexible.yaml') || shipped[0];
    select.value = first.name;
    loadScenario(first.name, first.text);
    page.ready = true;
    requestAnimationFrame(animate);
  }, (error) => {
    setStatus(`the simulator did not load: ${error.message}`, true);
  });
})();
