#pragma once
// The spectrum of a recorded channel against the model (`bhadyn spectrum --png`): the Welch PSD on
// a log scale (log10 of the density in the channel's unit squared per Hz) against frequency [Hz],
// the peaks found as markers and the case's natural frequencies as vertical lines labelled with
// their mode and kind (lateral, axial, torsional in their own colours). Draws the result it is
// given; runs nothing.

#include "bhadyn/render/plot.hpp"
#include "bhadyn/signal/field_spectrum.hpp"

namespace bhadyn::render {

PlotSpec spectrum_plot(const signal::FieldSpectrum& result, const signal::ChannelSpectrum& channel);

}  // namespace bhadyn::render
