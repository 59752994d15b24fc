#pragma once
// A progress line on stderr ("\r[####....] 3/8 ...", "\rmotorka: frame 3 of 0-9") is written over in
// place and left without its newline; whatever is printed next must end it first, so that an error
// is a line of its own.
namespace motorka::app {

void progressLineOpened();
// Ends an open progress line with its newline (nothing if none is open).
void endProgressLine();

}  // namespace motorka::app
