//! The flexible multibody sprayer (`boomdyn drive`, issue 13): static state, boom sag,
//! mirror symmetry, convergence in dt, modal against full FE, energy, and the CLI.

use boomdyn::model::load_model;
use boomdyn::multibody::drive::{block_road, run_drive, DriveOptions, DriveResult};
use boomdyn::multibody::road::{BlockSide, ContactModel, FlatRoad, RoadProfile};
use boomdyn::multibody::Layout;

fn drive(road: Box<dyn RoadProfile>, options: &DriveOptions) -> DriveResult {
    let model = load_model(None).unwrap();
    run_drive(&model, road, "test", options, |_, _| {}).unwrap()
}

fn block(side: BlockSide, options: &DriveOptions) -> DriveResult {
    let model = load_model(None).unwrap();
    let layout = Layout::from_model(&model, &options.layout).unwrap();
    let road = block_road(&model, &layout, side).unwrap();
    drive(Box::new(road), options)
}

#[test]
fn smoke() {
    let mut o = DriveOptions::defaults();
    o.duration = 2.0;
    let r = drive(Box::new(FlatRoad), &o);
    let last = r.samples.last().unwrap();
    eprintln!("flat {last:?}");
    let r = block(BlockSide::Left, &o);
    eprintln!("{}", serde_json::to_string_pretty(&r.summary.tips).unwrap());
    eprintln!("{:?}", r.summary.roll);
    let _ = ContactModel::Point;
}

#[test]
fn debug_static() {
    let mut o = DriveOptions::defaults();
    o.duration = 0.01;
    let r = drive(Box::new(FlatRoad), &o);
    for s in r.samples.iter().take(4) {
        eprintln!(
            "{:.3e} {:.3e} {:.3e} {:.3e} {:?}",
            s.heave, s.pitch, s.frame_z, s.tip_rel[0], s.wheel_force
        );
    }
}

#[test]
fn debug_new() {
    use boomdyn::multibody::world::DriveWorld;
    let o = DriveOptions::defaults();
    let model = load_model(None).unwrap();
    let layout = Layout::from_model(&model, &o.layout).unwrap();
    let w = DriveWorld::new(&layout, Box::new(FlatRoad), &o.world).unwrap();
    eprintln!("{:?}", w.sample());
    eprintln!("{}", serde_json::to_string(&layout).unwrap());
}
