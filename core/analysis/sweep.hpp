// Design sweeps: the random-road indexes of a system over a full-factorial grid
// of named parameters (Ding et al. 2016 sec. 5.4, Figs. 13-21). One header for
// the whole workflow; its parts:
//   sweep/grid.hpp       variables, their specs, point order, shards
//   sweep/evaluator.hpp  one point from scratch; metric names
//   sweep/runner.hpp     threads, shards, checkpoints, resume, budget, cancellation
//   sweep/selection.hpp  feasible set and best compromise
//   sweep/result_io.hpp  result JSON/CSV, merge of shards, checkpoint format
#pragma once

#include <hydronet/analysis/sweep/evaluator.hpp>
#include <hydronet/analysis/sweep/grid.hpp>
#include <hydronet/analysis/sweep/result_io.hpp>
#include <hydronet/analysis/sweep/runner.hpp>
#include <hydronet/analysis/sweep/selection.hpp>
