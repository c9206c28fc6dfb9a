// The `flexarm` JavaScript API (docs/web.md), appended to flexarm.js after Emscripten's module
// factory (createFlexarmModule, --extern-post-js). It is window.flexarm on a page and
// module.exports under Node:
//
//   await flexarm.ready;
//   const {summary, columns} = flexarm.run(yamlText, {source: 'arm.yaml', overrides: {...}});
//   flexarm.modes(yamlText, [0.1, -0.3]);           // `flexarm modes --theta 0.1,-0.3`
//   flexarm.shaper('zvd', 1.5, 0.05);               // `flexarm shaper --type zvd ... --json`
//
// The module's entries (web/bindings.cpp) return {error, kind} for what the command line would
// refuse; here that becomes a thrown FlexarmError whose message is the command's one line
// without its "flexarm: " prefix (name: InputError, UsageError or InternalError).
(function (root, factory) {
  'use strict';

  class FlexarmError extends Error {
    constructor(message, kind) {
      super(message);
      this.name = kind;
      this.kind = kind;
    }
  }

  let native = null;
  const api = {};

  function nativeModule() {
    if (native === null) {
      throw new Error('flexarm: the module is still loading: await flexarm.ready first');
    }
    return native;
  }

  function unwrap(value) {
    if (value !== null && typeof value === 'object' && typeof value.error === 'string') {
      throw new FlexarmError(value.error, value.kind);
    }
    return value;
  }

  function requireText(value, what) {
    if (typeof value !== 'string') {
      throw new TypeError(`flexarm: ${what}: expected a string, got ${typeof value}`);
    }
    return value;
  }

  // An override's value as YAML text: strings as they are (YAML: "0.1", "zvdd", "[1, 2]"),
  // numbers in JavaScript's shortest round-trip digits, arrays as flow sequences.
  function yamlValue(value, key) {
    if (typeof value === 'string') {
      return value;
    }
    if (typeof value === 'number') {
      if (!Number.isFinite(value)) {
        throw new TypeError(`flexarm: override ${key}: expected a finite number, got ${value}`);
      }
      return String(value);
    }
    if (typeof value === 'boolean') {
      return value ? 'true' : 'false';
    }
    if (Array.isArray(value)) {
      return '[' + value.map((entry) => yamlValue(entry, key)).join(', ') + ']';
    }
    throw new TypeError(`flexarm: override ${key}: expected a string, number, boolean or array`);
  }

  // {source, overrides} -> [source, [[key, yaml], ...]]. Overrides: an object of key paths
  // ("arm.payload.mass": 0.1, "control.kp": [150, 150]) or an array of [key, value] pairs.
  function scenarioOptions(options) {
    const given = options || {};
    const source = given.source === undefined ? 'scenario.yaml' : requireText(given.source, 'source');
    const entries = Array.isArray(given.overrides)
      ? given.overrides
      : Object.entries(given.overrides || {});
    const pairs = entries.map(([key, value]) => [requireText(key, 'override key'), yamlValue(value, key)]);
    return [source, pairs];
  }

  /// Simulates a scenario (YAML text): {summary, columns, header, summaryText}. summary is
  /// summary.json's object as `flexarm run` writes it (summaryText: the file's text); columns maps
  /// each timeseries.csv column to a Float64Array; header lists the columns in the file's order. A run that diverges returns
  /// with summary.complete false and summary.message saying why, its rows up to then kept.
  api.run = function run(yaml, options) {
    const [source, pairs] = scenarioOptions(options);
    const out = unwrap(nativeModule().run(requireText(yaml, 'scenario'), source, pairs));
    // out.columnMajor views the module's memory until the next run: copied here in one block
    // (TypedArray.prototype.set), into one array that the columns are views of. For study 2's
    // 145 000 numbers this takes some 3 ms in Chromium, the same with ArrayBuffer.slice: the
    // fresh 1.2 MB the result owns most likely, not the copy (0.14 ms in Node).
    const rows = out.rows;
    const values = new Float64Array(out.columnMajor.length);
    values.set(out.columnMajor);
    const columns = {};
    out.header.forEach((name, c) => {
      columns[name] = values.subarray(c * rows, (c + 1) * rows);
    });
    return {summary: JSON.parse(out.summary), columns, header: out.header, summaryText: out.summary};
  };

  /// `flexarm modes` as an object: at `theta` (hub angles in rad, one per link; omitted: the
  /// scenario's start), or an array of such configurations, which gives an array of objects.
  /// options.hubRate: the modes about a steady rotation (`--hub-rate`).
  api.modes = function modes(yaml, theta, options) {
    const [source, pairs] = scenarioOptions(options);
    const many = Array.isArray(theta) && theta.length > 0 && (Array.isArray(theta[0]) || ArrayBuffer.isView(theta[0]));
    const configurations = theta === undefined || theta === null ? [] : many ? theta.map((angles) => Array.from(angles, Number)) : [Array.from(theta, Number)];
    const hubRate = options && options.hubRate !== undefined ? Number(options.hubRate) : undefined;
    const text = unwrap(nativeModule().modes(requireText(yaml, 'scenario'), source, pairs, configurations, many, hubRate));
    return JSON.parse(text);
  };

  function shaperOptions(options, curve) {
    const given = options || {};
    return {
      tolerance: given.tolerance === undefined ? 0.05 : Number(given.tolerance),
      band: given.band === undefined ? null : Array.from(given.band),
      insensitivity: given.insensitivity === undefined ? null : Number(given.insensitivity),
      sensitivityRange: curve ? Array.from(given.range === undefined ? [0, 2] : given.range) : null,
      sensitivityPoints: curve ? Number(given.points === undefined ? 401 : given.points) : 0,
    };
  }

  function list(value) {
    return Array.isArray(value) || ArrayBuffer.isView(value) ? Array.from(value, Number) : [Number(value)];
  }

  /// `flexarm shaper --type TYPE --frequency F --damping Z --json` as an object (amplitudes,
  /// times, type, frequency_hz, damping_ratio, length_s, delay_s, insensitivity_5pct; several
  /// frequencies make a multi-mode shaper). options: tolerance, band [lo, hi], insensitivity.
  api.shaper = function shaper(type, frequencyHz, damping, options) {
    const out = unwrap(nativeModule().shaper(requireText(type, 'type'), list(frequencyHz), list(damping),
                                       shaperOptions(options, false)));
    return JSON.parse(out.json);
  };

  /// The shaper's sensitivity curve (`--sensitivity`): {frequency_ratio, residual_vibration}
  /// as Float64Arrays, over options.range (default [0, 2]) at options.points (default 401).
  api.sensitivity = function sensitivity(type, frequencyHz, damping, options) {
    const out = unwrap(nativeModule().shaper(requireText(type, 'type'), list(frequencyHz), list(damping),
                                       shaperOptions(options, true)));
    return {frequency_ratio: out.frequency_ratio, residual_vibration: out.residual_vibration};
  };

  /// The scenario's YAML tree (overrides applied) and its model: links (length, mass_per_length,
  /// flexural_rigidity, modes, natural_frequencies_hz), coordinate_names, joint_indices, the
  /// control law's name and the shaper types.
  api.describe = function describe(yaml, options) {
    const [source, pairs] = scenarioOptions(options);
    return JSON.parse(unwrap(nativeModule().describe(requireText(yaml, 'scenario'), source, pairs)));
  };

  /// The scenario's model for drawing: points(q, pointsPerLink = 25, magnification = 1) gives the
  /// bent arm at the generalised coordinates q (timeseries.csv's theta_i and d_i_j, in the order of
  /// describe().coordinate_names) as a Float64Array of x, y pairs, link after link. dispose()
  /// frees it.
  api.arm = function arm(yaml, options) {
    const [source, pairs] = scenarioOptions(options);
    const shape = new (nativeModule().ArmShape)(requireText(yaml, 'scenario'), source, pairs);
    const error = shape.error();
    if (error !== null) {
      shape.delete();
      unwrap(error);
    }
    let disposed = false;
    return {
      links: shape.linkCount(),
      coordinates: shape.coordinateCount(),
      points(q, pointsPerLink = 25, magnification = 1) {
        if (disposed) {
          throw new Error('flexarm: arm: used after dispose()');
        }
        const out = shape.points(Array.from(q), pointsPerLink, magnification);
        if (out === null) {
          throw new RangeError(`flexarm: arm.points: expected ${shape.coordinateCount()} coordinates and at least 2 points per link`);
        }
        return out;
      },
      dispose() {
        if (!disposed) {
          disposed = true;
          shape.delete();
        }
      },
    };
  };

  /// The scenario with its overrides applied, as YAML text (what a run of it reads).
  api.scenarioText = function scenarioText(yaml, options) {
    const [source, pairs] = scenarioOptions(options);
    return unwrap(nativeModule().scenarioWithOverrides(requireText(yaml, 'scenario'), source, pairs));
  };

  /// timeseries.csv's text of a run's result ({header, columns}), by the native writer: the
  /// same bytes `flexarm run` writes.
  api.timeseriesCsv = function timeseriesCsv(result) {
    const header = result.header;
    const rows = header.length === 0 ? 0 : result.columns[header[0]].length;
    const values = new Float64Array(rows * header.length);
    header.forEach((name, c) => {
      const column = result.columns[name];
      for (let r = 0; r < rows; r += 1) {
        values[r * header.length + c] = column[r];
      }
    });
    return unwrap(nativeModule().timeseriesCsv(header, values));
  };

  api.shaperTypes = function shaperTypes() {
    return nativeModule().shaperTypes();
  };

  api.FlexarmError = FlexarmError;
  api.version = null;
  api.ready = factory({print: () => {}, printErr: () => {}}).then((loaded) => {
    native = loaded;
    api.version = loaded.version();
    return api;
  });

  // Under Node, Emscripten's MODULARIZE glue has made module.exports its factory: the API instead.
  if (typeof module === 'object' && module !== null && 'exports' in module) {
    module.exports = api;
  }
  root.flexarm = api;
})(typeof globalThis !== 'undefined' ? globalThis : this, createFlexarmModule);
