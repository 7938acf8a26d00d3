#pragma once

// How many threads OpenCV's own parallel loops may use in this process: the loops inside the detectors,
// remap, resize and filters (cv::parallel_for_, on Debian's OpenCV a TBB pool of one thread per core).
// It is process-wide and separate from plucker's own threads (`--threads`, which run images side by
// side). A runner whose parallelism is its processes — a Dask worker of one thread, one per core — sets 1
// so that two workers on two cores do not run four busy threads; the results do not depend on it
// (OpenCV's loops split pixels, never sums).

namespace plucker::opencv {

// num_threads ≥ 1: at most that many; 0: OpenCV's default (every core). Negative values are treated as 0.
void SetOpenCvThreads(int num_threads);

// What OpenCV will use now (≥ 1).
int OpenCvThreads();

}  // namespace plucker::opencv
