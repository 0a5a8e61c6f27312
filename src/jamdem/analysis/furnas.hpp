#pragma once
/// The Furnas model of a binary packing in the limit δ → 0 (Furnas, Ind. Eng. Chem. 23, 1052
/// (1931); Petit et al., PRL 125, 215501 (2020), Eq. (1)). With φ_RCP the random close packing
/// of one species and X_S the volume concentration of small particles:
///   large branch  φ = φ_RCP / (1 − X_S)                      (large spheres carry the load,
///                                                            the small ones fill their voids)
///   mixed branch  φ = φ_RCP / (φ_RCP + (1 − φ_RCP) X_S)      (the small spheres form the
///                                                            matrix around the large ones)
/// They cross at X̂* = (1 − φ_RCP)/(2 − φ_RCP) with φ = φ_RCP (2 − φ_RCP), the densest packing;
/// φ_J is the lower of the two. Preconditions: 0 < φ_RCP < 1, 0 ≤ X_S ≤ 1 (< 1 for the large
/// branch).
namespace jamdem {

/// φ_RCP / (1 − X_S).
double furnas_large_branch(double x_small, double phi_rcp);

/// φ_RCP / (φ_RCP + (1 − φ_RCP) X_S).
double furnas_mixed_branch(double x_small, double phi_rcp);

/// X̂* = (1 − φ_RCP) / (2 − φ_RCP), where the branches meet.
double furnas_crossing(double phi_rcp);

/// φ_RCP (2 − φ_RCP), the packing fraction at the crossing (the maximum of φ_J).
double furnas_peak(double phi_rcp);

/// φ_J(X_S): the large branch below X̂*, the mixed branch from X̂* on.
double furnas_phi_j(double x_small, double phi_rcp);

}  // namespace jamdem
