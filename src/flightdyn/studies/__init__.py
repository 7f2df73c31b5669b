"""Front end: the questions of the seed's sessions 1-3 and of the level turn, each answered with a figure and its numbers."""
