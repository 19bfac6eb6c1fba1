//! `./build.sh check F.json …`: checks exercise files natively, as the player and the packager
//! do (src/exercise: the same parser), without building the wasm: every mistake by field, exit
//! status 0 when every file is sound, 1 otherwise (2 for a file that cannot be read). A tool
//! beside the library, not one of its modules: here in tools/, as the JS tools are.

use std::process::ExitCode;

use tablet_crushing_lab::exercise;

fn main() -> ExitCode {
    let files: Vec<String> = std::env::args().skip(1).collect();
    if files.is_empty() {
        eprintln!("usage: ./build.sh check EXERCISE.json …");
        return ExitCode::from(2);
    }
    let mut status = 0u8;
    for file in &files {
        match std::fs::read_to_string(file) {
            Err(e) => {
                println!("{file}: cannot be read: {e}");
                status = 2;
            }
            Ok(text) => match exercise::parse(&text) {
                Ok(x) => println!(
                    "{file}: sound ({} task(s), {} point(s), pass mark {} %)",
                    x.tasks.len(),
                    x.max_points(),
                    x.pass * 100.0
                ),
                Err(errors) => {
                    println!("{file}: {} mistake(s)", errors.len());
                    for e in errors {
                        println!("  {e}");
                    }
                    status = status.max(1);
                }
            },
        }
    }
    ExitCode::from(status)
}
