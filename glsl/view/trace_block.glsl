// The camera view's rays (view/trace.frag.glsl): the camera and the environment, written by
// host/gl/view_pass.cpp once a frame. Positions relative to the view's origin, as SreflView's.
// Host inputs: SREFL_HOST_BINDING_TRACE (host/shader_interface.hpp), SREFL_HOST_UNIFORM_BLOCK(b).
#ifndef SREFL_GUARD_TRACE_BLOCK
#define SREFL_GUARD_TRACE_BLOCK
SREFL_HOST_UNIFORM_BLOCK(SREFL_HOST_BINDING_TRACE) SreflTrace {
    vec4 srefl_trace_eye;          // xyz: the camera's position, w: where a reflected ray starts (its t0)
    vec4 srefl_trace_right;        // xyz: right * tan(fov/2) * width/height, w: the target's width [pixels]
    vec4 srefl_trace_up;           // xyz: up * tan(fov/2), w: the target's height [pixels]
    vec4 srefl_trace_forward;      // xyz: the unit view direction, w: unused
    vec4 srefl_trace_environment;  // rgb: the environment's radiance [W/(sr m^2)], w: unused
};
#endif
