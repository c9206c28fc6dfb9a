// build/web/index.html in headless Chromium, driven by puppeteer-core (tests/web/run.sh makes the
// native references and calls this). Checks, each failure named:
//   - the page loads from file:// and asks for nothing but file:, data: and blob: URLs;
//   - study 2 (scenarios/semicircle_flexible.yaml) through window.flexarm.run against the native
//     `flexarm run` of the same file, twice:
//       as shipped (rtol 3e-5): the run's figures move by up to ~5e-4 relative under a change of
//       one ulp in one input (a link's E), so WebAssembly's arithmetic (musl's libm, Eigen without
//       SIMD, clang) cannot meet 1e-6 there; the test prints how many figures do, and requires
//       them within 1e-3 (the integrator's counters within 5 %);
//       at rtol 1e-10, atol 1e-12 (the same file otherwise): every summary.json figure within 1e-6
//       relative, the integrator's step and evaluation counts within 1 %;
//     figures under 1e-12 in magnitude (round-off about zero) within 1e-12 absolute,
//     compute_seconds (a wall time) left out, strings and booleans equal; timeseries.csv: the same
//     columns and rows, each value within 1e-6 of its column's largest magnitude at rtol 1e-10
//     (as shipped, within 0.25: the accelerations differ by ~10 % where the steps differ);
//   - flexarm.modes and flexarm.shaper against `flexarm modes --theta` and `flexarm shaper --json`;
//   - a broken scenario refused with the command line's message;
//   - a slider moved: the run, the plots, the figures and the drawing change;
//   - the median time of flexarm.run on study 2 in the page, printed against the 16 ms target.
// Usage: node tests/web/test_page.mjs --page INDEX_HTML --scenario YAML --native RUN_DIR
//          --tight-scenario YAML --tight-native RUN_DIR --modes JSON --shaper JSON
//          --broken YAML --broken-message TEXT
// FLEXARM_WEB_TEST_MODULES: the node_modules holding puppeteer-core.
import {createRequire} from 'node:module';
import {mkdtempSync, readFileSync, rmSync, statSync, readdirSync} from 'node:fs';
import {tmpdir} from 'node:os';
import {dirname, join} from 'node:path';
import {pathToFileURL} from 'node:url';

const args = {};
for (let k = 2; k < process.argv.length; k += 2) {
  args[process.argv[k].replace(/^--/, '')] = process.argv[k + 1];
}
for (const name of ['page', 'scenario', 'native', 'tight-scenario', 'tight-native', 'modes', 'shaper', 'broken',
                    'broken-message']) {
  if (!args[name]) {
    console.error(`test_page: --${name} is required`);
    process.exit(2);
  }
}
const modules = process.env.FLEXARM_WEB_TEST_MODULES;
if (!modules) {
  console.error('test_page: FLEXARM_WEB_TEST_MODULES (the node_modules with puppeteer-core) is not set');
  process.exit(2);
}
const puppeteer = createRequire(join(modules, 'noop.js'))('puppeteer-core');

const relativeTolerance = 1e-6;
const shippedTolerance = 1e-3;
const roundOff = 1e-12;
// The page's target for a run of study 2 is a frame at 60 Hz, 16 ms: printed as met or not. The
// test fails over FLEXARM_WEB_MEDIAN_LIMIT_MS (default 50: a build gone wrong, e.g. unoptimised),
// since on a machine busy with other work the median measures the load as much as the page
// (docs/web.md); FLEXARM_WEB_MEDIAN_LIMIT_MS=16 holds the test to the target.
const medianTargetMs = 16;
const medianLimitMs = Number(process.env.FLEXARM_WEB_MEDIAN_LIMIT_MS || 50);
// The integrator's own work, not the arm's: counted steps and evaluations.
const counters = new Set(['.integrator.steps', '.integrator.rhs_evaluations', '.integrator.jacobian_evaluations']);
const failures = [];
const fail = (text) => failures.push(text);
const note = (text) => console.log(`test_page: ${text}`);

// ---- Native references -----------------------------------------------------------------------

function nativeRun(folder) {
  const summary = JSON.parse(readFileSync(join(folder, 'summary.json'), 'utf8'));
  const lines = readFileSync(join(folder, 'timeseries.csv'), 'utf8').trimEnd().split('\n');
  const header = lines[0].split(',');
  const columns = header.map(() => []);
  for (const line of lines.slice(1)) {
    line.split(',').forEach((cell, c) => columns[c].push(cell === '' ? NaN : Number(cell)));
  }
  return {summary, header, columns};
}
const shipped = {text: readFileSync(args.scenario, 'utf8'), source: args.scenario, native: nativeRun(args.native)};
const tight = {text: readFileSync(args['tight-scenario'], 'utf8'), source: args['tight-scenario'],
               native: nativeRun(args['tight-native'])};
const scenarioText = shipped.text;
const nativeModes = JSON.parse(readFileSync(args.modes, 'utf8'));
const nativeShaper = JSON.parse(readFileSync(args.shaper, 'utf8'));
const brokenText = readFileSync(args.broken, 'utf8');
const brokenMessage = readFileSync(args['broken-message'], 'utf8').trim();

// Walks two JSON values side by side: numbers within the tolerances, the rest equal. Returns
// the figures compared and the largest relative difference among those compared relatively.
// options: tolerance (relative), counterTolerance (for the integrator's counters), report (false:
// count the figures over the tolerance without failing).
function compareJson(what, expected, got, options = {}, path = '',
                     stats = {numbers: 0, figures: 0, roundOff: [], worst: 0, worstPath: '', over: [], countersOver: []}) {
  const tolerance = options.tolerance ?? relativeTolerance;
  if (typeof expected === 'number') {
    if (typeof got !== 'number') {
      fail(`${what}${path}: expected the number ${expected}, got ${JSON.stringify(got)}`);
      return stats;
    }
    stats.numbers += 1;
    const scale = Math.max(Math.abs(expected), Math.abs(got));
    if (scale < roundOff) {
      stats.roundOff.push(`${path || '.'} (${expected} / ${got})`);
      return stats;
    }
    const relative = Math.abs(expected - got) / scale;
    const counter = counters.has(path);
    if (!counter && relative > stats.worst) {
      stats.worst = relative;
      stats.worstPath = path;
    }
    const limit = counter && options.counterTolerance !== undefined ? options.counterTolerance : tolerance;
    if (!(relative <= relativeTolerance)) {
      (counter ? stats.countersOver : stats.over).push(`${path} ${relative.toExponential(1)}`);
    }
    if (!counter) {
      stats.figures += 1;
    }
    if (!(relative <= limit)) {
      fail(`${what}${path}: native ${expected}, page ${got} (relative difference ${relative.toExponential(2)}, limit ${limit})`);
    }
  } else if (Array.isArray(expected)) {
    if (!Array.isArray(got) || got.length !== expected.length) {
      fail(`${what}${path}: expected ${expected.length} entries, got ${JSON.stringify(got)}`);
      return stats;
    }
    expected.forEach((entry, k) => compareJson(what, entry, got[k], options, `${path}[${k}]`, stats));
  } else if (expected !== null && typeof expected === 'object') {
    if (got === null || typeof got !== 'object' || Array.isArray(got)) {
      fail(`${what}${path}: expected an object, got ${JSON.stringify(got)}`);
      return stats;
    }
    const keys = Object.keys(expected);
    if (JSON.stringify(keys) !== JSON.stringify(Object.keys(got))) {
      fail(`${what}${path}: keys ${JSON.stringify(Object.keys(got))}, native ${JSON.stringify(keys)}`);
    }
    for (const key of keys) {
      if (path === '' && key === 'compute_seconds') {
        continue;  // a wall time
      }
      compareJson(what, expected[key], got[key], options, `${path}.${key}`, stats);
    }
  } else if (expected !== got) {
    fail(`${what}${path}: native ${JSON.stringify(expected)}, page ${JSON.stringify(got)}`);
  }
  return stats;
}

// ---- The browser -----------------------------------------------------------------------------

const profile = mkdtempSync(join(tmpdir(), 'flexarm-chromium-'));
const launched = Date.now();
const browser = await puppeteer.launch({
  executablePath: '/usr/bin/chromium',
  headless: true,
  userDataDir: profile,
  args: ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run', '--disable-sync',
         '--disable-background-networking', '--disable-component-update', '--disable-dev-shm-usage'],
});
try {
  note(`${await browser.version()}`);
  const page = await browser.newPage();
  const elsewhere = [];
  page.on('request', (request) => {
    const url = request.url();
    if (!/^(file|data|blob):/.test(url)) {
      elsewhere.push(url);
    }
  });
  const pageErrors = [];
  page.on('pageerror', (error) => pageErrors.push(error.message));
  await page.setViewport({width: 1400, height: 1000});
  await page.goto(pathToFileURL(args.page).href, {waitUntil: 'load'});
  await page.waitForFunction(() => window.flexarmPage && window.flexarmPage.ready && window.flexarmPage.runs > 0,
                             {timeout: 60000});
  note(`page ready after ${Date.now() - launched} ms (flexarm ${await page.evaluate(() => flexarm.version)})`);
  const first = await page.evaluate(() => ({
    scenario: window.flexarmPage.scenario.name,
    error: window.flexarmPage.error,
    status: document.getElementById('status').textContent,
    plots: Object.keys(window.flexarmPage.plots).sort(),
    scenarios: document.querySelectorAll('#scenario-select option').length,
  }));
  note(`first run: ${first.status}`);
  if (first.error !== null) {
    fail(`the page's first run failed: ${first.error}`);
  }
  for (const plot of ['deflection', 'modes', 'path', 'sensitivity', 'theta', 'torque']) {
    if (!first.plots.includes(plot)) {
      fail(`the page has no ${plot} plot (it has ${first.plots.join(', ')})`);
    }
  }
  if (first.scenarios < 5) {
    fail(`the scenario picker offers ${first.scenarios} scenarios`);
  }

  // ---- Study 2 against the native run ---------------------------------------------------------
  const compareRun = async (label, run, options) => {
    const got = await page.evaluate((text, source) => {
      const result = flexarm.run(text, {source});
      const columns = {};
      for (const [name, values] of Object.entries(result.columns)) {
        columns[name] = Array.from(values);
      }
      return {summary: result.summary, header: result.header, columns};
    }, run.text, run.source);
    const stats = compareJson(`${label} summary`, run.native.summary, got.summary, options);
    note(`${label}: summary: ${stats.figures} figures besides the integrator's 3 counters; ` +
         `within 1e-6 relative: ${stats.figures - stats.over.length} ` +
         (stats.over.length > 0 ? `(1e-6 NOT MET: ${stats.over.join(', ')})` : '(1e-6 met)') +
         `; the largest relative difference ${stats.worst.toExponential(2)} (${stats.worstPath}), ` +
         `required ${options.tolerance}; the counters: ${stats.countersOver.join(', ') || 'equal'}`);
    if (stats.roundOff.length > 0) {
      note(`${label}: ${stats.roundOff.length} figures are round-off about zero (under ${roundOff}), ` +
           `compared absolutely: ${stats.roundOff.join(', ')}`);
    }
    const {header, columns} = run.native;
    if (JSON.stringify(got.header) !== JSON.stringify(header)) {
      fail(`${label} timeseries columns: page ${got.header.join(',')}, native ${header.join(',')}`);
      return;
    }
    let worst = 0;
    let worstName = '';
    header.forEach((name, c) => {
      const expected = columns[c];
      const values = got.columns[name];
      if (values.length !== expected.length) {
        fail(`${label} timeseries ${name}: ${values.length} rows in the page, ${expected.length} native`);
        return;
      }
      const scale = Math.max(roundOff, ...expected.map(Math.abs));
      let columnWorst = 0;
      for (let r = 0; r < expected.length; r += 1) {
        const difference = Math.abs(expected[r] - values[r]) / scale;
        if (!(difference <= columnWorst)) {
          columnWorst = Number.isNaN(difference) ? Infinity : difference;
        }
      }
      if (columnWorst > worst) {
        worst = columnWorst;
        worstName = name;
      }
      if (!(columnWorst <= options.columnTolerance)) {
        fail(`${label} timeseries ${name}: differs from native by ${columnWorst.toExponential(2)} of its largest magnitude`);
      }
    });
    note(`${label}: timeseries: ${header.length} columns x ${columns[0].length} rows, the largest ` +
         `difference ${worst.toExponential(2)} of its column's largest magnitude (${worstName}), required ${options.columnTolerance}`);
  };
  // As shipped, the accelerations (dd_*) differ by up to ~10 % of their peaks where the two runs'
  // steps differ: only a gross difference fails there.
  await compareRun('study 2 as shipped (rtol 3e-5)', shipped,
                   {tolerance: shippedTolerance, counterTolerance: 0.05, columnTolerance: 0.25});
  await compareRun('study 2 at rtol 1e-10', tight,
                   {tolerance: relativeTolerance, counterTolerance: 0.01, columnTolerance: relativeTolerance});

  // ---- modes, shaper, errors -------------------------------------------------------------------
  const modes = await page.evaluate((text, source) => flexarm.modes(text, [0.3, -0.6], {source}),
                                    scenarioText, args.scenario);
  const modeStats = compareJson('modes', nativeModes, modes, {tolerance: 1e-9});
  note(`modes at theta 0.3,-0.6: ${modeStats.numbers} numbers, the largest relative difference ${modeStats.worst.toExponential(2)}`);
  const shaper = await page.evaluate(() => flexarm.shaper('zvd', 1.5, 0.05));
  const shaperStats = compareJson('shaper', nativeShaper, shaper, {tolerance: 1e-12});
  note(`shaper zvd 1.5 Hz 0.05: ${shaperStats.numbers} numbers, the largest relative difference ${shaperStats.worst.toExponential(2)}`);
  const refusal = await page.evaluate((text, source) => {
    try {
      flexarm.run(text, {source});
      return null;
    } catch (error) {
      return {name: error.name, message: error.message};
    }
  }, brokenText, args.broken);
  if (refusal === null || `flexarm: ${refusal.message}` !== brokenMessage) {
    fail(`a broken scenario: page ${JSON.stringify(refusal)}, native "${brokenMessage}"`);
  } else {
    note(`a broken scenario refused as natively (${refusal.name}): ${refusal.message}`);
  }
  const badShaper = await page.evaluate(() => {
    try {
      flexarm.shaper('zzz', 1.5, 0.05);
      return null;
    } catch (error) {
      return error.message;
    }
  });
  if (badShaper === null || !badShaper.startsWith("--type: unknown shaper type 'zzz'")) {
    fail(`an unknown shaper type: ${JSON.stringify(badShaper)}`);
  }

  // ---- A slider --------------------------------------------------------------------------------
  const snapshot = () => page.evaluate(() => {
    const p = window.flexarmPage;
    const canvas = document.getElementById('arm');
    return {
      runs: p.runs,
      overrides: p.overrides,
      peak: p.result.summary.max_abs_tip_deflection[0],
      deflection: Array.from(p.plots.deflection.data[1].slice(0, 4000)).reduce((a, b) => a + Math.abs(b), 0),
      modes: Array.from(p.plots.modes.data[1]).reduce((a, b) => a + b, 0),
      figures: document.getElementById('figures').textContent,
      canvas: canvas.toDataURL().length,
    };
  });
  const before = await snapshot();
  await page.evaluate(() => {
    const input = document.getElementById('slider-payload');
    input.value = String(Math.min(1000, Number(input.value) + 300));
    input.dispatchEvent(new Event('input', {bubbles: true}));
  });
  await page.waitForFunction((runs) => window.flexarmPage.runs > runs, {timeout: 20000}, before.runs);
  const after = await snapshot();
  note(`payload slider: overrides ${JSON.stringify(after.overrides)}, peak tip deflection ` +
       `${(before.peak * 1e3).toFixed(3)} -> ${(after.peak * 1e3).toFixed(3)} mm`);
  if (!('arm.payload.mass' in after.overrides)) {
    fail(`the payload slider did not change the run's overrides: ${JSON.stringify(after.overrides)}`);
  }
  for (const [what, changed] of [['the peak', after.peak !== before.peak],
                                 ['the deflection plot', after.deflection !== before.deflection],
                                 ['the modes plot', after.modes !== before.modes],
                                 ['the figures of merit', after.figures !== before.figures]]) {
    if (!changed) {
      fail(`moving the payload slider left ${what} as it was`);
    }
  }
  if (after.canvas < 2000) {
    fail('the arm drawing is empty');
  }
  const shaped = await page.evaluate(async () => {
    const p = window.flexarmPage;
    const runs = p.runs;
    const select = document.getElementById('shaper-type');
    select.value = 'zvd';
    select.dispatchEvent(new Event('change', {bubbles: true}));
    while (p.runs === runs) {
      await new Promise((resolve) => requestAnimationFrame(resolve));
    }
    const curve = p.plots.sensitivity.data[1];
    return {type: p.result.summary.shaper.type, overrides: p.overrides, minimum: Math.min(...curve), error: p.error};
  });
  note(`shaper zvd chosen: ${JSON.stringify(shaped)}`);
  if (shaped.type !== 'zvd' || !(shaped.minimum < 0.01)) {
    fail(`choosing a ZVD shaper: ${JSON.stringify(shaped)}`);
  }

  // ---- Time of a run ---------------------------------------------------------------------------
  const timing = await page.evaluate((text, source) => {
    for (let k = 0; k < 5; k += 1) {
      flexarm.run(text, {source});
    }
    const times = [];
    const compute = [];
    for (let k = 0; k < 41; k += 1) {
      const start = performance.now();
      const result = flexarm.run(text, {source});
      times.push(performance.now() - start);
      compute.push(1e3 * result.summary.compute_seconds);
    }
    times.sort((a, b) => a - b);
    compute.sort((a, b) => a - b);
    return {median: times[20], min: times[0], max: times[40], computeMedian: compute[20]};
  }, scenarioText, args.scenario);
  note(`flexarm.run of study 2 in the page: median ${timing.median.toFixed(1)} ms over 41 runs ` +
       `(min ${timing.min.toFixed(1)}, max ${timing.max.toFixed(1)}; of which runScenario, as ` +
       `summary.compute_seconds, median ${timing.computeMedian.toFixed(1)}): the ${medianTargetMs} ms ` +
       `target ${timing.median < medianTargetMs ? 'met' : 'NOT MET'} (the test's limit ${medianLimitMs} ms)`);
  if (!(timing.median < medianLimitMs)) {
    fail(`the median run of study 2 takes ${timing.median.toFixed(1)} ms in the page, over ${medianLimitMs} ms`);
  }

  if (elsewhere.length > 0) {
    fail(`the page asked for ${elsewhere.length} URLs off the machine: ${elsewhere.slice(0, 5).join(' ')}`);
  }
  if (pageErrors.length > 0) {
    fail(`errors in the page: ${pageErrors.join(' | ')}`);
  }
} finally {
  await browser.close();
  rmSync(profile, {recursive: true, force: true});
}

const webDir = dirname(args.page);
const bytes = readdirSync(webDir).reduce((sum, name) => sum + statSync(join(webDir, name)).size, 0);
note(`build/web: ${bytes} bytes (${readdirSync(webDir).join(', ')}), limit 2000000`);
if (bytes >= 2000000) {
  fail(`build/web holds ${bytes} bytes`);
}

if (failures.length > 0) {
  for (const failure of failures) {
    console.error(`test_page: FAILED: ${failure}`);
  }
  process.exit(1);
}
note('all checks passed');
