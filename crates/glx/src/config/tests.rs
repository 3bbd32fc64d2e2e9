//! Config enumeration, attributes, matching and sorting on made-up visual lists.

use super::*;

fn truecolor(id: u64, depth: c_int) -> VisualDesc {
    VisualDesc {
        visualid: id,
        screen: 0,
        depth,
        class: TRUE_COLOR,
        red_mask: 0xff0000,
        green_mask: 0xff00,
        blue_mask: 0xff,
    }
}

fn xvfb() -> Vec<VisualDesc> {
    vec![
        truecolor(0x21, 24),
        VisualDesc {
            class: DIRECT_COLOR,
            ..truecolor(0x22, 24)
        },
        VisualDesc {
            class: PSEUDO_COLOR,
            red_mask: 0,
            green_mask: 0,
            blue_mask: 0,
            ..truecolor(0x23, 8)
        },
        truecolor(0x24, 32),
    ]
}

fn pairs(p: &[(c_int, c_int)]) -> Request {
    Request::from_pairs(p).expect("valid list")
}

#[test]
fn visuals_differing_only_in_id_get_configs_once() {
    let mut visuals = xvfb();
    visuals.push(truecolor(0x389, 24));
    visuals.push(VisualDesc {
        class: DIRECT_COLOR,
        ..truecolor(0x38a, 24)
    });
    visuals.push(truecolor(0x38b, 32));
    visuals.push(truecolor(0x38c, 16));
    visuals[7].red_mask = 0xf800;
    visuals[7].green_mask = 0x7e0;
    visuals[7].blue_mask = 0x1f;
    let configs = all_configs(&visuals);
    // The three duplicates add nothing; the 16-bit visual differs (depth and masks).
    assert_eq!(configs.len(), 3 * 48 + 24);
    assert!(configs
        .iter()
        .all(|c| ![0x389, 0x38a, 0x38b].contains(&c.visual.visualid)));
    // A duplicate's configs still decode (for its XVisualInfo in glXCreateContext).
    let dup = FbConfig::decode(visuals[4], (0x389 * 64 + 1) as c_int).unwrap();
    assert_eq!(dup.visual.visualid, 0x389);
}

#[test]
fn every_usable_visual_gets_its_configs_with_unique_decodable_ids() {
    let configs = all_configs(&xvfb());
    // 48 for each 24-bit visual; the 32-bit visual only with alpha.
    assert_eq!(configs.len(), 2 * 48 + 24);
    let mut ids: Vec<c_int> = configs.iter().map(|c| c.id()).collect();
    ids.sort();
    ids.dedup();
    assert_eq!(ids.len(), configs.len());
    for c in &configs {
        assert_eq!(FbConfig::decode(c.visual, c.id()), Some(*c));
        assert_eq!(FbConfig::visual_of(c.id()), c.visual.visualid);
        assert_eq!(c.attrib(GLX_FBCONFIG_ID), Some(c.id()));
        assert_eq!(
            c.attrib(GLX_DRAWABLE_TYPE),
            Some(GLX_WINDOW_BIT | GLX_PIXMAP_BIT | GLX_PBUFFER_BIT)
        );
        assert_eq!(c.attrib(GLX_CONFIG_CAVEAT), Some(GLX_NONE));
        assert_eq!(c.attrib(GLX_RENDER_TYPE), Some(GLX_RGBA_BIT));
    }
    assert!(configs.iter().all(|c| c.visual.class != PSEUDO_COLOR));
    // GLX_BUFFER_SIZE is never below the visual's depth.
    assert!(configs
        .iter()
        .all(|c| c.attrib(GLX_BUFFER_SIZE).unwrap() >= c.visual.depth));
    assert_eq!(
        FbConfig::decode(xvfb()[3], (0x24 * 64 + 1) as c_int),
        None,
        "a 32-bit visual without alpha"
    );
    // Another visual's id, an unused variant, garbage: not configs of this visual.
    let v = xvfb()[0];
    assert_eq!(FbConfig::decode(v, (0x22 * 64) as c_int), None);
    assert_eq!(FbConfig::decode(v, (0x21 * 64 + 6) as c_int), None);
    assert_eq!(FbConfig::decode(v, -5), None);
}

#[test]
fn attributes_come_from_masks_and_variant() {
    let v = VisualDesc {
        depth: 16,
        red_mask: 0xf800,
        green_mask: 0x07e0,
        blue_mask: 0x001f,
        ..truecolor(0x40, 16)
    };
    let c = FbConfig {
        visual: v,
        double_buffered: true,
        depth_bits: 16,
        stencil_bits: 8,
        accum_bits: 16,
        alpha_bits: 8,
    };
    let get = |a| c.attrib(a).unwrap();
    assert_eq!(
        [GLX_RED_SIZE, GLX_GREEN_SIZE, GLX_BLUE_SIZE, GLX_ALPHA_SIZE].map(get),
        [5, 6, 5, 8]
    );
    assert_eq!(get(GLX_BUFFER_SIZE), 24);
    assert_eq!(get(GLX_DEPTH_SIZE), 16);
    assert_eq!(get(GLX_STENCIL_SIZE), 8);
    assert_eq!(get(GLX_ACCUM_ALPHA_SIZE), 16);
    assert_eq!(get(GLX_DOUBLEBUFFER), 1);
    assert_eq!(get(GLX_VISUAL_ID), 0x40);
    assert_eq!(get(GLX_X_VISUAL_TYPE), GLX_TRUE_COLOR);
    assert_eq!(c.attrib(0x7777), None);
    assert_eq!(c.visual_attrib(GLX_RGBA), Some(1));
    assert_eq!(c.visual_attrib(GLX_DRAWABLE_TYPE), None);
}

#[test]
fn empty_request_sorts_by_the_spec_rules() {
    let configs = all_configs(&xvfb());
    let out = pairs(&[]).choose(&configs);
    assert_eq!(out.len(), configs.len());
    let first = out[0];
    // Rule 3 (smaller buffer size: no alpha), 4 (single first), 8 (larger depth),
    // 9 (smaller stencil), 11 (TrueColor first).
    assert_eq!(first.alpha_bits, 0);
    assert!(!first.double_buffered);
    assert_eq!(first.depth_bits, 24);
    assert_eq!(first.stencil_bits, 0);
    assert_eq!(first.visual.class, TRUE_COLOR);
    // Accumulation bits were not asked for: rule 10 does not separate these two.
    assert_eq!(out[1].accum_bits, 16 - first.accum_bits);
    let buffer: Vec<c_int> = out
        .iter()
        .map(|c| c.attrib(GLX_BUFFER_SIZE).unwrap())
        .collect();
    assert!(buffer.windows(2).all(|w| w[0] <= w[1]));
}

#[test]
fn waffle_request_gets_a_double_buffered_rgba8_window_config() {
    let configs = all_configs(&xvfb());
    let req = pairs(&[
        (GLX_BUFFER_SIZE, 32),
        (GLX_RED_SIZE, 8),
        (GLX_GREEN_SIZE, 8),
        (GLX_BLUE_SIZE, 8),
        (GLX_ALPHA_SIZE, 8),
        (GLX_DEPTH_SIZE, 0),
        (GLX_STENCIL_SIZE, 0),
        (GLX_SAMPLE_BUFFERS, 0),
        (GLX_DOUBLEBUFFER, 1),
        (GLX_ACCUM_RED_SIZE, 0),
        (GLX_DRAWABLE_TYPE, GLX_WINDOW_BIT),
        (GLX_RENDER_TYPE, GLX_RGBA_BIT),
    ]);
    let out = req.choose(&configs);
    assert!(!out.is_empty());
    assert!(out.iter().all(|c| c.double_buffered && c.alpha_bits == 8));
    assert_eq!(out[0].depth_bits, 24);
    assert_eq!(out[0].stencil_bits, 0);
    assert_eq!(out[0].visual.visualid, 0x21);
}

#[test]
fn exact_mask_dont_care_and_fbconfig_id() {
    let configs = all_configs(&xvfb());
    let single = pairs(&[(GLX_DOUBLEBUFFER, 0)]).choose(&configs);
    assert!(single.iter().all(|c| !c.double_buffered));
    assert_eq!(single.len(), configs.len() / 2);
    let any = pairs(&[
        (GLX_DOUBLEBUFFER, GLX_DONT_CARE),
        (GLX_RED_SIZE, GLX_DONT_CARE),
    ]);
    assert_eq!(any.choose(&configs).len(), configs.len());
    let direct = pairs(&[(GLX_X_VISUAL_TYPE, GLX_DIRECT_COLOR)]).choose(&configs);
    assert!(direct.iter().all(|c| c.visual.class == DIRECT_COLOR));
    // Without GLX_WINDOW_BIT in the drawable type the visual type is ignored.
    let pbuf = pairs(&[
        (GLX_X_VISUAL_TYPE, GLX_DIRECT_COLOR),
        (GLX_DRAWABLE_TYPE, GLX_PBUFFER_BIT),
    ]);
    assert_eq!(pbuf.choose(&configs).len(), configs.len());
    assert!(pairs(&[(GLX_RENDER_TYPE, GLX_COLOR_INDEX_BIT)])
        .choose(&configs)
        .is_empty());
    assert!(pairs(&[(GLX_STEREO, 1)]).choose(&configs).is_empty());
    assert!(pairs(&[(GLX_LEVEL, 1)]).choose(&configs).is_empty());
    assert!(pairs(&[(GLX_SAMPLES, 4)]).choose(&configs).is_empty());
    let target = configs[77];
    let by_id = pairs(&[(GLX_FBCONFIG_ID, target.id()), (GLX_DOUBLEBUFFER, 5)]);
    assert_eq!(by_id.choose(&configs), vec![target]);
    assert!(pairs(&[(GLX_FBCONFIG_ID, 3)]).choose(&configs).is_empty());
    // Ignored attributes still take a value; unknown attributes fail the whole list.
    assert_eq!(
        pairs(&[(GLX_MAX_PBUFFER_WIDTH, 99999)])
            .choose(&configs)
            .len(),
        configs.len()
    );
    assert_eq!(Request::from_pairs(&[(0x7777, 1)]), None);
    assert_eq!(Request::from_pairs(&[(GLX_LEVEL, GLX_DONT_CARE)]), None);
}

#[test]
fn larger_and_smaller_sorting() {
    let configs = all_configs(&xvfb());
    // Depth 1 is met by 16 and 24; larger depth sorts first (rule 8).
    let d = pairs(&[(GLX_DEPTH_SIZE, 1)]).choose(&configs);
    assert!(d.iter().all(|c| c.depth_bits >= 16));
    assert_eq!(d[0].depth_bits, 24);
    // Stencil: smaller first (rule 9), 8 required.
    let s = pairs(&[(GLX_STENCIL_SIZE, 1)]).choose(&configs);
    assert!(s.iter().all(|c| c.stencil_bits == 8));
    // Asked-for accumulation bits: larger first (rule 10).
    let a = pairs(&[(GLX_ACCUM_RED_SIZE, 1)]).choose(&configs);
    assert!(a.iter().all(|c| c.accum_bits == 16));
    // Asked-for alpha: more colour bits first (rule 2) beats the smaller buffer (rule 3).
    let al = pairs(&[(GLX_ALPHA_SIZE, GLX_DONT_CARE), (GLX_RED_SIZE, 1)]).choose(&configs);
    assert_eq!(al[0].alpha_bits, 0);
}

#[test]
fn choose_visual_lists() {
    let configs = all_configs(&xvfb());
    // glxgears: RGBA, DOUBLEBUFFER, DEPTH 1.
    let gears = Request::from_visual_list(&[GLX_RGBA, GLX_DOUBLEBUFFER, GLX_DEPTH_SIZE, 1])
        .unwrap()
        .choose(&configs);
    assert!(gears[0].double_buffered);
    assert_eq!(gears[0].depth_bits, 24);
    assert_eq!(gears[0].visual.class, TRUE_COLOR);
    // No GLX_DOUBLEBUFFER: single-buffered only (table 3.8, exact, default False).
    let single = Request::from_visual_list(&[GLX_RGBA, GLX_RED_SIZE, 1]).unwrap();
    assert!(single.choose(&configs).iter().all(|c| !c.double_buffered));
    // No GLX_RGBA: colour index, which softgl does not have.
    let ci = Request::from_visual_list(&[GLX_DOUBLEBUFFER]).unwrap();
    assert!(ci.choose(&configs).is_empty());
    // GLX_FBCONFIG_ID is ignored but takes a value; a missing value or unknown
    // attribute fails.
    let fb = Request::from_visual_list(&[GLX_RGBA, GLX_FBCONFIG_ID, 1]).unwrap();
    assert!(!fb.choose(&configs).is_empty());
    assert_eq!(Request::from_visual_list(&[GLX_RGBA, GLX_DEPTH_SIZE]), None);
    assert_eq!(Request::from_visual_list(&[GLX_RGBA, 0x7777]), None);
}

#[test]
fn default_config_of_a_visual() {
    let c = FbConfig::default_for(truecolor(0x21, 24));
    assert!(c.double_buffered);
    assert_eq!(
        (c.depth_bits, c.stencil_bits, c.accum_bits, c.alpha_bits),
        (24, 8, 16, 0)
    );
    assert_eq!(FbConfig::default_for(truecolor(0x24, 32)).alpha_bits, 8);
    assert_eq!(FbConfig::decode(c.visual, c.id()), Some(c));
}
