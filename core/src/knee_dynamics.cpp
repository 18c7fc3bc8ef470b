// Implemented by the knee owner.
