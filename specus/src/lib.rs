//! Specus: the scene graph, fed by Ermes messages, and its wgpu renderer
