#pragma once
//! \file parallel_tasks.h
//! \brief A small work-sharing loop over independent tasks: threads take task indices in
//! increasing order from a shared counter, the calling thread works too and is the only one that
//! reports progress, and the first exception of any thread stops the others and is rethrown.
//! Results stay deterministic when every task writes only its own outputs.

#include <functional>
#include <string>

#include "lq/util/progress.h"

namespace lq {

//! \brief Run task(worker, i) for every i in [0, n_tasks) on `threads` threads.
//! \param[in] n_tasks number of tasks (>= 0).
//! \param[in] threads threads to use (>= 1; the calling thread is worker 0, the others 1..threads-1).
//! \param[in] task called once per task; `worker` identifies the thread so that callers can keep
//!            one workspace per worker.
//! \param[in] weight optional: the amount of work of task i (e.g. its faces), for progress; when
//!            empty every task counts 1.
//! \param[in] progress called from the calling thread about every 1% of the total weight with
//!            phase `phase`; returning false cancels (lq::Cancelled is thrown once all threads
//!            have stopped).
//! \throw whatever a task threw first.
void parallel_tasks(int n_tasks, int threads, const std::function<void(int worker, int task)>& task,
                    const std::function<long long(int task)>& weight, const Progress& progress,
                    const std::string& phase);

}  // namespace lq
