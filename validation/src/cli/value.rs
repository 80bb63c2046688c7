//! Naming the option that lost its value: the numeric and quantity
//! options accept a leading `-` (so that `-1` or `-1e-6` reaches the range
//! check and its message instead of being read as a flag), so clap takes
//! the next option as the value of one given none, and reports only what
//! follows.

use std::ffi::OsString;

/// `Err` if `value` is a long flag (`--name`), the next option.
fn not_a_flag(value: &str) -> Result<(), String> {
    let is_flag = value
        .strip_prefix("--")
        .and_then(|rest| rest.chars().next())
        .is_some_and(|c| c.is_ascii_alphabetic());
    if is_flag {
        Err(format!(
            "no value given (the next argument is the option {value})"
        ))
    } else {
        Ok(())
    }
}

/// Where a command line failed to parse, the first option of `command`'s
/// subcommand that takes a value but is directly followed by another
/// option (`--gamma --rs 1e-6`): clap reports only the stray value that
/// follows (`1e-6`), which does not name the option that lost it.
pub fn option_without_value(command: &clap::Command, args: &[OsString]) -> Option<String> {
    let args: Vec<&str> = args.iter().skip(1).filter_map(|a| a.to_str()).collect();
    let sub = command.find_subcommand(args.first()?)?;
    args.windows(2).find_map(|pair| {
        let name = pair[0].strip_prefix("--")?;
        let takes_value = sub
            .get_arguments()
            .any(|a| a.get_long() == Some(name) && a.get_action().takes_values());
        let why = not_a_flag(pair[1]).err()?;
        takes_value.then(|| format!("error: --{name}: {why}"))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_option_followed_by_an_option_is_named() {
        let command = clap::Command::new("t").subcommand(
            clap::Command::new("run")
                .arg(clap::Arg::new("gamma").long("gamma"))
                .arg(clap::Arg::new("rs").long("rs"))
                .arg(
                    clap::Arg::new("json")
                        .long("json")
                        .action(clap::ArgAction::SetTrue),
                ),
        );
        let args = |line: &str| line.split(' ').map(OsString::from).collect::<Vec<_>>();
        let message = option_without_value(&command, &args("t run --gamma --rs 1e-6")).unwrap();
        assert!(
            message.contains("--gamma") && message.contains("--rs"),
            "{message}"
        );
        assert_eq!(
            option_without_value(&command, &args("t run --json --rs 1e-6")),
            None
        );
        assert_eq!(
            option_without_value(&command, &args("t run --gamma 1 --rs 2")),
            None
        );
    }

    #[test]
    fn a_long_flag_is_no_value_but_a_negative_number_is_one() {
        assert!(not_a_flag("--rs").is_err());
        for value in ["-1", "-1e-6", "-inf", "--", "-", "--5", "340 ± 20"] {
            assert!(not_a_flag(value).is_ok(), "{value}");
        }
    }
}
