#include "plucker/opencv/opencv_threads.h"

#include <opencv2/core/utility.hpp>

namespace plucker::opencv {

// cv::setNumThreads takes a negative count for "the default"; 0 there means "no threads at all"
// (every loop runs on the caller), which is 1 here.
void SetOpenCvThreads(int num_threads) { cv::setNumThreads(num_threads > 0 ? num_threads : -1); }

int OpenCvThreads() { return cv::getNumThreads(); }

}  // namespace plucker::opencv
