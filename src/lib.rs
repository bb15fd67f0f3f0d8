//! mouthsync
