"""Every chart, in one style (matplotlib): the library computes, this layer draws, front ends place the figures."""
