// The viewer's response in words (the summary panel) and the look-ahead's ancestry: functions of
// the GraspResponse JSON alone, with no DOM or three.js.

// The text of an enum value in proto3 JSON (its full name, e.g. "PHYSICS_STATE_VALIDATED"),
// without the prefix: "VALIDATED". The JSON leaves out a value of 0 (UNSPECIFIED): "".
function enumText(value, prefix) {
  return typeof value === 'string' && value.startsWith(prefix) ? value.slice(prefix.length) : '';
}

function physicsState(physics) { return enumText(physics.state, 'PHYSICS_STATE_').toLowerCase(); }

export function physicsVerdict(physics) {
  const state = physicsState(physics);
  if (state !== 'validated') return state || 'skipped';
  const r = physics.result || {};
  if (r.stable) return 'STABLE';
  return `UNSTABLE${r.reason ? ` (${r.reason})` : ''}`;
}

export function mm(metres) { return `${(1000 * (metres || 0)).toFixed(1)} mm`; }

export function summaryText(resp) {
  const lines = [];
  const parse = resp.parse || {};
  lines.push(`prompt A        ${parse.promptA || ''}`);
  const forbidden = (parse.parts || []).filter((p) => p.forbidden).map((p) => p.name);
  const forbiddenText = forbidden.join(', ') || parse.forbiddenPart || '(none)';
  lines.push(`forbidden part  ${forbiddenText}`);
  lines.push(`prompt B        ${parse.promptB || ''}`);
  const region = resp.noRegion ? ' (no region)' : '';
  lines.push(`F               ${resp.forbiddenPoints || 0} points${region}`);
  const sample = resp.sample || {};
  const diag = sample.diagnostics || {};
  const count = (sample.particles || []).length;
  lines.push(`grasp           particle ${sample.selected || 0} of ${count}`);
  lines.push(`model           ${sample.model || ''}`);
  const events = diag.resampling || [];
  lines.push(`resampling      ${events.length ? '' : 'none'}`);
  for (const e of events) {
    const distinct = new Set(e.ancestors || []).size;
    lines.push(`  step ${e.step || 0}: ESS ${(e.effectiveSampleSize || 0).toFixed(1)}, ` +
               `${distinct} distinct ancestors`);
  }
  const unique = diag.uniqueParticles || [];
  if (unique.length) lines.push(`unique at end   ${unique[unique.length - 1]}`);
  if (resp.physics) {
    lines.push(`physics         ${physicsVerdict(resp.physics)}`);
    const r = resp.physics.result || {};
    if (physicsState(resp.physics) === 'validated') {
      lines.push(`  max penetration ${mm(r.maxPenetrationM)}`);
      for (const d of r.directions || []) {
        const g = (d.gravity || []).map((v) => v.toFixed(0)).join(', ');
        lines.push(`  g (${g}) ${d.held ? 'held   ' : 'DROPPED'} moved ${mm(d.displacementM)}, ` +
                   `turned ${((d.rotationRad || 0) * 180 / Math.PI).toFixed(1)} deg, ` +
                   `${d.contactCount || 0} contacts`);
      }
    }
  }
  for (const w of resp.warnings || []) lines.push(`warning         ${w}`);
  lines.push(`time            ${(resp.totalS || 0).toFixed(3)} s`);
  for (const s of resp.stages || []) {
    const seconds = (s.durationS || 0).toFixed(3);
    const stage = enumText(s.stage, 'STAGE_').toLowerCase();
    lines.push(`  ${stage.padEnd(10)} ${seconds} s ${enumText(s.code, 'STAGE_CODE_')}`);
  }
  return lines.join('\n');
}

// Per final particle k, its row at every step: walking back from the end, a resampling at step i
// (recorded after that step's look-ahead) maps row k to ancestors[k] (sampler.proto).
export function ancestryRows(lookahead, resampling) {
  const events = new Map(resampling.map((e) => [e.step || 0, e.ancestors || []]));
  const rows = [];
  for (let k = 0; k < lookahead.numParticles; ++k) {
    const path = new Array(lookahead.numSteps);
    let row = k;
    for (let i = lookahead.numSteps - 1; i >= 0; --i) {
      if (events.has(i)) row = events.get(i)[row];
      path[i] = row;
    }
    rows.push(path);
  }
  return rows;
}
