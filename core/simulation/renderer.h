#pragma once

#include "core/geometry/camera.h"
#include "core/geometry/stereo_rig.h"
#include "core/simulation/simulator.h"

#include <Eigen/Core>
#include <opencv2/core/mat.hpp>

#include <cstdint>
#include <vector>

namespace swarmtrack {

// Radius in pixels of the image of a sphere of `radius` at camera depth
// `depth` (f * radius / depth, with f the mean focal length).
double ProjectedRadius(const Camera& camera, double radius, double depth);

// Draws spheres as dark anti-aliased discs on a bright background, as a
// backlit camera sees flies: an 8-bit gray image of the camera's size. Each
// disc is centred on the projected sphere centre with ProjectedRadius; a
// pixel's darkness is its exact covered area (integrated over
// options.coverage_samples sub-columns, exact along y), overlapping discs
// combine as independent occluders. Gaussian sensor noise comes from
// `noise_seed`, so the same inputs give the same image.
cv::Mat RenderFrame(const Camera& camera, const std::vector<Eigen::Vector3d>& centers,
                    double object_radius, const RenderOptions& options, uint64_t noise_seed);

// One frame of a simulation in one view, with the scenario's own noise seed.
cv::Mat RenderSimulationFrame(const SimulationResult& result, const SimulationOptions& options,
                              int frame, View view);

}  // namespace swarmtrack
