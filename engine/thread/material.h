#pragma once
// A suture material: the mechanical and geometric parameters of a thread (SI units).

#include <string>

#include "engine/math/types.h"

namespace engine {

struct Material {
  std::string name;
  Real diameter = 0.25e-3;           ///< mechanical diameter of the cross-section [m]
  Real collisionDiameter = 0.25e-3;  ///< diameter used for contacts [m]
  Real youngModulus = 7e9;           ///< E [Pa]
  Real poissonRatio = 0.35;          ///< nu [-]
  Real density = 1530;               ///< [kg/m^3]
  Real ruptureForce = 17.4;          ///< tension at which the thread breaks [N]

  Real radius() const { return 0.5 * diameter; }
  Real area() const { return kPi * radius() * radius(); }
  // Second moment of area of the circular section about a diameter [m^4].
  Real secondMoment() const { return kPi * radius() * radius() * radius() * radius() / 4; }
  Real polarMoment() const { return 2 * secondMoment(); }
  // G = E / (2 (1 + nu)) (the reference text's formula has a typo, DESIGN.md errata).
  Real shearModulus() const { return youngModulus / (2 * (1 + poissonRatio)); }
  // Timoshenko shear coefficient of a solid circular section, kappa = 6 (1 + nu) / (7 + 6 nu).
  Real shearCoefficient() const { return 6 * (1 + poissonRatio) / (7 + 6 * poissonRatio); }
  Real axialStiffness() const { return youngModulus * area(); }    ///< E A [N]
  Real bendingStiffness() const { return youngModulus * secondMoment(); }  ///< E I [N m^2]
  Real linearDensity() const { return density * area(); }          ///< [kg/m]
};

}  // namespace engine
