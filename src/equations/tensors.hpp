#pragma once
// The small tensors of the x-z plane that the pair terms and closures pass around, as plain values
// (a particle's share of a structure of arrays, never stored per particle in this form).
namespace gs {

// Symmetric 2D stress tensor (xx, xz, zz), e.g. the sub-particle-scale turbulent stress.
struct Stress {
  double xx, xz, zz;
};

// Velocity gradient of a particle: d(u, w)/d(x, z).
struct VelocityGradient {
  double dudx, dudz, dwdx, dwdz;
};

// A symmetric 2x2 matrix, e.g. the kernel correction L of one particle.
struct CorrectionMatrix {
  double xx, xz, zz;
};

}  // namespace gs
