// bench-plot: the scaling CSV of bench-compare as a PNG plot (bench.md "Scaling").
//   bench-plot --csv FILE --out FILE.png [--title TEXT] [--size WxH] [--no-ratio]
#include "bench_plot.h"

int main(int argc, char** argv) {
    return tumble::benchplot::RunBenchPlot(argc, argv);
}
