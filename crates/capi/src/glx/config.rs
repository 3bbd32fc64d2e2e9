//! FBConfigs and visuals (GLX 1.4 sections 3.3.2, 3.3.3), glXGetConfig (3.4). Owner: glx helper.
