// One vertex of a plan at t, as every arc kernel evaluates it: t <= 0 gives P
// and t >= 1 gives P' (bit-exact endpoints); otherwise the shared functions of
// morph/plan_layout.h, exactly as the CPU reference. Included by arc.comp,
// arc_strided.comp and arc_instances.comp after they declare the buffers
// records[], axes[] and targets[] (bindings MORPH_BINDING_RECORDS, _AXES,
// _TARGETS). `r` is the record (and axis word) to read, `v` the target; `s`
// the keyed segment's local time.
vec3 morphPoint(uint r, uint v, uint method, float t, float s) {
  if (!(t > 0.0f)) return records[r].origin_angle.xyz;
  if (!(t < 1.0f)) return targets[v].xyz;
  if (method == MORPH_METHOD_LINEAR) return (1.0f - t) * records[r].origin_angle.xyz + t * targets[v].xyz;
  if (method == MORPH_METHOD_KEYED) return morphArcKeyed(records[r], axes[r], s);
  if (method == MORPH_METHOD_PAPER) return morphArcPaper(records[r], axes[r], t);
  return morphArcUniform(records[r], axes[r], t);
}
