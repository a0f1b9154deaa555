//! Psaltria: the Carmina C compiler and its metered, sandboxed register virtual machine
