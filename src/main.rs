use launcher::*;
fn main() {
    let l = Launcher::default();
    for engines in [3, 4] {
        let t = Thrust::paper_fit(engines).unwrap();
        let r = simulate(&l, &t, &Settings::default());
        match r {
            Ok(r) => println!("{}", serde_json::to_string_pretty(&r.summary).unwrap()),
            Err(e) => println!("error: {e}"),
        }
    }
}
