// The wavefront kernels, one per shaders/<name>.comp, in the order a pass runs them. The one list:
// shaders/CMakeLists.txt compiles every kernel named here, and host/gpu/kernels.h makes the Kernel enum
// and the table of SPIR-V from it. A new kernel is a line here and its .comp file.
// HOLLOW_KERNEL(Enum, file): Kernel::k<Enum> runs shaders/<file>.comp. No include guard: the includer
// defines HOLLOW_KERNEL and includes this file where it needs the list.
HOLLOW_KERNEL(GenerateCameraRays, generate_camera_rays)
HOLLOW_KERNEL(PrepareDispatch, prepare_dispatch)
HOLLOW_KERNEL(IntersectClosest, intersect_closest)
HOLLOW_KERNEL(ShadeMisses, shade_misses)
HOLLOW_KERNEL(TraceGuideRays, trace_guide_rays)
HOLLOW_KERNEL(EvaluateMaterials, evaluate_materials)
HOLLOW_KERNEL(ScatterSplitCopies, scatter_split_copies)
HOLLOW_KERNEL(TraceShadowRays, trace_shadow_rays)
HOLLOW_KERNEL(UpdateFilm, update_film)
