// A rig vertex's point this frame, as both rig kernels write it (rig.comp:
// vec4; rig_strided.comp: an interleaved vertex buffer): the neutral plus
// every active target's arc, summed in the CPU reference's order
// (morph/rig.h evaluateRig). Included after the buffers are declared.
vec3 morphRigPoint(uint v) {
  vec3 p = neutral[v].xyz;
  MorphRigSum s;
  s.value = p;
  s.any = false;
  uint end = offsets[v + 1u];
  for (uint e = offsets[v]; e < end; ++e) {
    MorphRigWeight w = weights[entry_targets[e]];
    if (!(w.w > 0.0f)) continue;
    uint at = e * w.segments + w.segment;  // this frame's segment of the entry
    s = morphRigAdd(s, p, morphRigArc(records[at], axes[at], targets[e].xyz, w, pc.method));
  }
  return s.value;
}
